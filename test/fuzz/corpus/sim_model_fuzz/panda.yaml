# Franka Emika Panda: seven revolute joints (one arm; the fingers are not part of the arm chain).
#
# Generated with `ace robot import franka.urdf --base panda_link0 --tip panda_hand`, checked by hand.
# Base: panda_link0 (the arm's base plate). Tip: panda_hand (the hand flange frame, rotated
# -45 deg about z from link8 as in the maker's URDF).
# The reference's wrist target 'l_ace'/'r_ace' sits on panda_hand with rpy (1.57, 0, 0) /
# (1.57, 3.14, 0): pass it as BuildOptions::tip_offset.
#
# Bimanual set-up: the reference's bimanual URDF mounts two of these arms at y = +0.5 m (left,
# prefix l_) and y = -0.5 m (right), same chain numbers; both use this file, with the mount as a
# fixed transform outside the chain. (Its l_panda_finger_joint2 mimics a joint that does not exist;
# the arm chain does not include the fingers, so that file error does not matter here.)
format: ace-model/1
name: "panda"
units: {length: m, angle: rad}

joints:
  - name: "panda_joint1"
    type: revolute
    parent: "panda_link0"
    child: "panda_link1"
    origin: {xyz: [0, 0, 0.333], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.175}
  - name: "panda_joint2"
    type: revolute
    parent: "panda_link1"
    child: "panda_link2"
    origin: {xyz: [0, 0, 0], rpy: [-1.57079632679, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -1.7628, upper: 1.7628, velocity: 2.175}
  - name: "panda_joint3"
    type: revolute
    parent: "panda_link2"
    child: "panda_link3"
    origin: {xyz: [0, -0.316, 0], rpy: [1.57079632679, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.175}
  - name: "panda_joint4"
    type: revolute
    parent: "panda_link3"
    child: "panda_link4"
    origin: {xyz: [0.0825, 0, 0], rpy: [1.57079632679, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -3.0718, upper: -0.0698, velocity: 2.175}
  - name: "panda_joint5"
    type: revolute
    parent: "panda_link4"
    child: "panda_link5"
    origin: {xyz: [-0.0825, 0.384, 0], rpy: [-1.57079632679, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.61}
  - name: "panda_joint6"
    type: revolute
    parent: "panda_link5"
    child: "panda_link6"
    origin: {xyz: [0, 0, 0], rpy: [1.57079632679, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -0.0175, upper: 3.7525, velocity: 2.61}
  - name: "panda_joint7"
    type: revolute
    parent: "panda_link6"
    child: "panda_link7"
    origin: {xyz: [0.088, 0, 0], rpy: [1.57079632679, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.61}
  - name: "panda_joint8"
    type: fixed
    parent: "panda_link7"
    child: "panda_link8"
    origin: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
  - name: "panda_hand_joint"
    type: fixed
    parent: "panda_link8"
    child: "panda_hand"
    origin: {xyz: [0, 0, 0], rpy: [0, 0, -0.785398163397]}

tips:
  - name: "panda_hand"
    link: "panda_hand"
