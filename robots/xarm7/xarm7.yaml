# UFACTORY xArm7: seven revolute joints.
#
# Generated with `ace robot import xarm7.urdf --tip link_eef` from the maker's URDF, checked by hand.
# Base: link_base (the mounting flange; every FK result is in this frame).
# Tip: link_eef, the tool flange (joint_eef: coincides with link7).
# The teleoperation reference puts its wrist target 'l_ace'/'r_ace' on the mounted hand, a fixed
# offset from this flange: pass it as BuildOptions::tip_offset.
# Limits: the URDF's (joints 1, 3, 5, 7 +-2 pi; velocity 3.14 rad/s).
format: ace-model/1
name: "xarm7"
units: {length: m, angle: rad}

joints:
  - name: "joint1"
    type: revolute
    parent: "link_base"
    child: "link1"
    origin: {xyz: [0, 0, 0.267], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.14}
  - name: "joint2"
    type: revolute
    parent: "link1"
    child: "link2"
    origin: {xyz: [0, 0, 0], rpy: [-1.5708, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -2.059, upper: 2.0944, velocity: 3.14}
  - name: "joint3"
    type: revolute
    parent: "link2"
    child: "link3"
    origin: {xyz: [0, -0.293, 0], rpy: [1.5708, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.14}
  - name: "joint4"
    type: revolute
    parent: "link3"
    child: "link4"
    origin: {xyz: [0.0525, 0, 0], rpy: [1.5708, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -0.19198, upper: 3.927, velocity: 3.14}
  - name: "joint5"
    type: revolute
    parent: "link4"
    child: "link5"
    origin: {xyz: [0.0775, -0.3425, 0], rpy: [1.5708, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.14}
  - name: "joint6"
    type: revolute
    parent: "link5"
    child: "link6"
    origin: {xyz: [0, 0, 0], rpy: [1.5708, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -1.69297, upper: 3.14159265359, velocity: 3.14}
  - name: "joint7"
    type: revolute
    parent: "link6"
    child: "link7"
    origin: {xyz: [0.076, 0.097, 0], rpy: [-1.5708, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.14}
  - name: "joint_eef"
    type: fixed
    parent: "link7"
    child: "link_eef"
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}

tips:
  - name: "link_eef"
    link: "link_eef"
