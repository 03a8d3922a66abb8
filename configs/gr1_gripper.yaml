# Fourier GR-1 humanoid with grippers, normal mode. Runs on the kinematic simulated arm.
platform: gr1_gripper
loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 500}
exo:
  source: emulator
  left: {model: robots/exo/left_arm.yaml, motion_seed: 51}
  right: {model: robots/exo/right_arm.yaml, motion_seed: 52}
hand: {source: scripted}
mapping:
  preset: gr1_gripper
  mode: normal
robot:
  backend: sim
  left: {model: robots/gr1/left_arm.yaml, end_effector: gripper}
  right: {model: robots/gr1/right_arm.yaml, end_effector: gripper}
