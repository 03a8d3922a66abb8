# Unitree H1 (4-joint arms) with Inspire hands, normal mode. Runs on the kinematic simulated
# arm (robot.backend: sim); configs/h1_inspire-hw.yaml selects the CAN backend (hal/h1).
platform: h1_inspire
loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 500}
exo:
  source: emulator
  left: {model: robots/exo/left_arm.yaml, motion_seed: 21}
  right: {model: robots/exo/right_arm.yaml, motion_seed: 22}
hand: {source: scripted}
mapping:
  preset: h1_inspire
  mode: normal
robot:
  backend: sim
  velocity_scale: 0.5
  left: {model: robots/h1/left_arm.yaml, end_effector: inspire_hand}
  right: {model: robots/h1/right_arm.yaml, end_effector: inspire_hand}
