# Fourier GR-1 (GR1T1), right arm: seven revolute joints, mirror of the left arm.
#
# Generated with `ace robot import GR1T1.urdf --base link_torso --tip r_hand_pitch`, checked by hand.
# Base: link_torso. Tip: r_hand_pitch; the reference's 'r_ace' is on it with rpy (3.14, -1.57, 0).
format: ace-model/1
name: "GR1T1"
units: {length: m, angle: rad}

joints:
  - name: "r_shoulder_pitch"
    type: revolute
    parent: "link_torso"
    child: "r_upper_arm_pitch"
    origin: {xyz: [0, -0.12663, 0.059037], rpy: [-0.43627, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -2.44, upper: 1.44, velocity: 9.11}
  - name: "r_shoulder_roll"
    type: revolute
    parent: "r_upper_arm_pitch"
    child: "r_upper_arm_roll"
    origin: {xyz: [0, -0.067, 0], rpy: [0.43627, 0, 0]}
    axis: [0.999999999925, 0, -1.22099999991e-05]
    limits: {lower: -3.27, upper: 0.57, velocity: 9.11}
  - name: "r_shoulder_yaw"
    type: revolute
    parent: "r_upper_arm_roll"
    child: "r_upper_arm_yaw"
    origin: {xyz: [0, -0.039996, -0.057473], rpy: [0, 0, 0]}
    axis: [1.22099999706e-05, 6.83489998353e-05, 0.99999999759]
    limits: {lower: -2.97, upper: 2.97, velocity: 7.33}
  - name: "r_elbow_pitch"
    type: revolute
    parent: "r_upper_arm_yaw"
    child: "r_lower_arm_pitch"
    origin: {xyz: [0, 1.2886e-05, -0.18853], rpy: [0, 0, 0]}
    axis: [0, 0.999999997664, -6.83499998403e-05]
    limits: {lower: -2.27, upper: 2.27, velocity: 7.33}
  - name: "r_wrist_yaw"
    type: revolute
    parent: "r_lower_arm_pitch"
    child: "r_hand_yaw"
    origin: {xyz: [0, 0, -0.0405], rpy: [0, 0, 0]}
    axis: [1.22099999706e-05, 6.83499998352e-05, 0.99999999759]
    limits: {lower: -2.97, upper: 2.97, velocity: 24.4}
  - name: "r_wrist_roll"
    type: revolute
    parent: "r_hand_yaw"
    child: "r_hand_roll"
    origin: {xyz: [0, 1.3775e-05, -0.20153], rpy: [0, 0, 0]}
    axis: [0.999999999925, 0, 1.22099999991e-05]
    limits: {lower: -0.87, upper: 0.96, velocity: 27.96}
  - name: "r_wrist_pitch"
    type: revolute
    parent: "r_hand_roll"
    child: "r_hand_pitch"
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0.999999997664, -6.83499998403e-05]
    limits: {lower: -0.61, upper: 0.61, velocity: 27.96}

tips:
  - name: "r_hand_pitch"
    link: "r_hand_pitch"
