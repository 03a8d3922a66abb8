# Unitree Z1: six revolute joints.
#
# Generated with `ace robot import z1.urdf --base link00 --tip link06`, checked by hand.
# Base: link00 (the arm base). Tip: link06, the flange after joint 6 (no gripper).
# Joint 2's lower limit and joint 3's upper limit are 0: the zero pose lies on both limits.
format: ace-model/1
name: "z1_description"
units: {length: m, angle: rad}

joints:
  - name: "joint1"
    type: revolute
    parent: "link00"
    child: "link01"
    origin: {xyz: [0, 0, 0.0585], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.61799387799, upper: 2.61799387799, velocity: 3.1415}
  - name: "joint2"
    type: revolute
    parent: "link01"
    child: "link02"
    origin: {xyz: [0, 0, 0.045], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: 0, upper: 2.96705972839, velocity: 3.1415}
  - name: "joint3"
    type: revolute
    parent: "link02"
    child: "link03"
    origin: {xyz: [-0.35, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -2.87979326579, upper: 0, velocity: 3.1415}
  - name: "joint4"
    type: revolute
    parent: "link03"
    child: "link04"
    origin: {xyz: [0.218, 0, 0.057], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -1.51843644924, upper: 1.51843644924, velocity: 3.1415}
  - name: "joint5"
    type: revolute
    parent: "link04"
    child: "link05"
    origin: {xyz: [0.07, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -1.34390352404, upper: 1.34390352404, velocity: 3.1415}
  - name: "joint6"
    type: revolute
    parent: "link05"
    child: "link06"
    origin: {xyz: [0.0492, 0, 0], rpy: [0, 0, 0]}
    axis: [1, 0, 0]
    limits: {lower: -2.79252680319, upper: 2.79252680319, velocity: 3.1415}

tips:
  - name: "link06"
    link: "link06"
