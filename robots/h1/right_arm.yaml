# Unitree H1, right arm: four revolute joints (shoulder pitch, roll, yaw; elbow).
#
# Generated with `ace robot import h1.urdf --base torso_link --tip right_hand_keypoint_link`,
# checked by hand. Base: torso_link. Tip: right_hand_keypoint_link, 0.3 m along x of the elbow
# link, rpy (3.14, 0, -1.57). Position-first IK, as the left arm.
format: ace-model/1
name: "h1_description"
units: {length: m, angle: rad}

joints:
  - name: "right_shoulder_pitch_joint"
    type: revolute
    parent: "torso_link"
    child: "right_shoulder_pitch_link"
    origin: {xyz: [0.0055, -0.15535, 0.42999], rpy: [-0.43633, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -2.44, upper: 1.44, velocity: 9}
  - name: "right_shoulder_roll_joint"
    type: revolute
    parent: "right_shoulder_pitch_link"
    child: "right_shoulder_roll_link"
    origin: {xyz: [-0.0055, -0.0565, -0.0165], rpy: [0.43633, 0, 0]}
    axis: [1, 0, 0]
    limits: {lower: -3.11, upper: 0.34, velocity: 9}
  - name: "right_shoulder_yaw_joint"
    type: revolute
    parent: "right_shoulder_roll_link"
    child: "right_shoulder_yaw_link"
    origin: {xyz: [0, 0, -0.1343], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -1.3, upper: 1.3, velocity: 20}
  - name: "right_elbow_joint"
    type: revolute
    parent: "right_shoulder_yaw_link"
    child: "right_elbow_link"
    origin: {xyz: [0.0185, 0, -0.198], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -1.25, upper: 1.57, velocity: 20}
  - name: "right_hand_keypoint_joint"
    type: fixed
    parent: "right_elbow_link"
    child: "right_hand_keypoint_link"
    origin: {xyz: [0.3, 0, 0], rpy: [3.14, 0, -1.57]}

tips:
  - name: "right_hand_keypoint_link"
    link: "right_hand_keypoint_link"
