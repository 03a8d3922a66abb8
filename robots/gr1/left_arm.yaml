# Fourier GR-1 (GR1T1), left arm: seven revolute joints (shoulder pitch, roll, yaw; elbow pitch;
# wrist yaw, roll, pitch).
#
# Generated with `ace robot import GR1T1.urdf --base link_torso --tip l_hand_pitch`, checked by hand.
# Base: link_torso (above the waist joints, which teleoperation holds at 0).
# Tip: l_hand_pitch, the wrist's last link. The reference's target 'l_ace' is on l_hand_pitch with
# rpy (0, 1.57, 3.14): pass it as BuildOptions::tip_offset.
# The URDF's axes carry CAD noise (e.g. wrist pitch axis (0, 1, 6.8e-5)); kept as exported.
format: ace-model/1
name: "GR1T1"
units: {length: m, angle: rad}

joints:
  - name: "l_shoulder_pitch"
    type: revolute
    parent: "link_torso"
    child: "l_upper_arm_pitch"
    origin: {xyz: [0, 0.12662, 0.059054], rpy: [0.4364, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -2.44, upper: 1.44, velocity: 9.11}
  - name: "l_shoulder_roll"
    type: revolute
    parent: "l_upper_arm_pitch"
    child: "l_upper_arm_roll"
    origin: {xyz: [0, 0.067, 0], rpy: [-0.4364, 0, 0]}
    axis: [0.999999999925, 0, -1.22099999991e-05]
    limits: {lower: -0.34, upper: 3.11, velocity: 9.11}
  - name: "l_shoulder_yaw"
    type: revolute
    parent: "l_upper_arm_roll"
    child: "l_upper_arm_yaw"
    origin: {xyz: [0, 0.040004, -0.057502], rpy: [0, 0, 0]}
    axis: [1.22099999706e-05, 6.83489998353e-05, 0.99999999759]
    limits: {lower: -2.97, upper: 2.97, velocity: 7.33}
  - name: "l_elbow_pitch"
    type: revolute
    parent: "l_upper_arm_yaw"
    child: "l_lower_arm_pitch"
    origin: {xyz: [0, 1.2887e-05, -0.18855], rpy: [0, 0, 0]}
    axis: [0, 0.999999997664, 6.83489998404e-05]
    limits: {lower: -2.27, upper: 2.27, velocity: 7.33}
  - name: "l_wrist_yaw"
    type: revolute
    parent: "l_lower_arm_pitch"
    child: "l_hand_yaw"
    origin: {xyz: [0, 0, -0.040504], rpy: [0, 0, 0]}
    axis: [1.22099999706e-05, 6.83489998353e-05, 0.99999999759]
    limits: {lower: -2.97, upper: 2.97, velocity: 24.4}
  - name: "l_wrist_roll"
    type: revolute
    parent: "l_hand_yaw"
    child: "l_hand_roll"
    origin: {xyz: [0, 1.3775e-05, -0.20155], rpy: [0, 0, 0]}
    axis: [0.999999999925, 0, -1.22109999991e-05]
    limits: {lower: -0.96, upper: 0.87, velocity: 27.96}
  - name: "l_wrist_pitch"
    type: revolute
    parent: "l_hand_roll"
    child: "l_hand_pitch"
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0.999999997664, 6.83489998404e-05]
    limits: {lower: -0.61, upper: 0.61, velocity: 27.96}

tips:
  - name: "l_hand_pitch"
    link: "l_hand_pitch"
