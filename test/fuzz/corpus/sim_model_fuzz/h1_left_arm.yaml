# Unitree H1, left arm: four revolute joints (shoulder pitch, roll, yaw; elbow).
#
# Generated with `ace robot import h1.urdf --base torso_link --tip left_hand_keypoint_link`, checked
# by hand. Base: torso_link (the torso, after torso_joint; the arm chain starts there).
# Tip: left_hand_keypoint_link, 0.3 m along x of the elbow link, yaw 1.57 (the URDF's hand point).
# The reference drives the 7-DoF h1_inspire arm to 'l_ace' on L_hand_base_link; this 4-DoF arm
# has no wrist, so IK on it is position-first (orientation is a secondary, low-weight goal).
format: ace-model/1
name: "h1_description"
units: {length: m, angle: rad}

joints:
  - name: "left_shoulder_pitch_joint"
    type: revolute
    parent: "torso_link"
    child: "left_shoulder_pitch_link"
    origin: {xyz: [0.0055, 0.15535, 0.42999], rpy: [0.43633, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -2.44, upper: 1.44, velocity: 9}
  - name: "left_shoulder_roll_joint"
    type: revolute
    parent: "left_shoulder_pitch_link"
    child: "left_shoulder_roll_link"
    origin: {xyz: [-0.0055, 0.0565, -0.0165], rpy: [-0.43633, 0, 0]}
    axis: [1, 0, 0]
    limits: {lower: -0.34, upper: 3.11, velocity: 9}
  - name: "left_shoulder_yaw_joint"
    type: revolute
    parent: "left_shoulder_roll_link"
    child: "left_shoulder_yaw_link"
    origin: {xyz: [0, 0, -0.1343], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -1.3, upper: 1.3, velocity: 20}
  - name: "left_elbow_joint"
    type: revolute
    parent: "left_shoulder_yaw_link"
    child: "left_elbow_link"
    origin: {xyz: [0.0185, 0, -0.198], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -1.25, upper: 1.57, velocity: 20}
  - name: "left_hand_keypoint_joint"
    type: fixed
    parent: "left_elbow_link"
    child: "left_hand_keypoint_link"
    origin: {xyz: [0.3, 0, 0], rpy: [0, 0, 1.57]}

tips:
  - name: "left_hand_keypoint_link"
    link: "left_hand_keypoint_link"
