# Two Franka Panda arms with parallel grippers, bimanual mode: when the operator's camera mounts
# touch, the robot grippers meet. The contact points below are the emulated operator's start
# pose; on a real rig hold the wrists together and read the FK (docs/mapping.md).
platform: franka_gripper_bimanual
loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 1000}
exo:
  source: emulator
  left: {model: robots/exo/left_arm.yaml, motion_seed: 41}
  right: {model: robots/exo/right_arm.yaml, motion_seed: 42}
hand: {source: scripted}
mapping:
  preset: franka_gripper
  mode: bimanual
  left:
    radius: 0.5
    contact_operator_point: [0.0348, 0.4757, 0.2678]
    contact_target_point: [-0.06, 0.45, 0.3]
  right:
    radius: 0.5
    contact_operator_point: [-0.0328, 0.4757, 0.2672]
    contact_target_point: [0.06, 0.45, 0.3]
robot:
  backend: sim
  left: {model: robots/franka_panda/panda.yaml, base_position: [0.0, 0.5, 0.0], end_effector: gripper}
  right: {model: robots/franka_panda/panda.yaml, base_position: [0.0, -0.5, 0.0], end_effector: gripper}
