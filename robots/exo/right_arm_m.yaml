# ACE exoskeleton, right arm, mobile mount
#
# The project's model of the ACE exoskeleton right arm,
# mobile mount (base pitched by 15 deg, wider joint 1 and 4 ranges).
# Six passive revolute joints (Dynamixel servos, IDs 1-6 from base to wrist), each turning
# about its local z axis, and a fixed frame ee_c on the wrist module: the wrist pose used for
# teleoperation mapping. Joint q = 0 is the servo angle after calibration (offset and sign).
#
# Frames:
#   base          mounting plate of the arm; FK results are expressed in this frame
#   upperarm      moved by joint 1; carries the upper-arm link (length upper_arm)
#   link_0        moved by joint 2, at the far end of the upper arm
#   connection    moved by joint 3
#   forearm_right moved by joint 4; carries the forearm link (length forearm)
#   link_1        moved by joint 5, at the far end of the forearm
#   wrist         moved by joint 6; carries the wrist module
#   ee_c          fixed on the wrist module: the tip frame (FK target)
#
# Adjustable links (magnetic, swappable modules): 'lengths' below; a deployment config may
# override any of them by name. Rotations are design values (multiples of pi/2 or pi/12)
# except the 0.645 deg tilt of joint 4;
# CAD rounding noise below 1e-5 rad and 1e-6 m is dropped.
format: ace-model/1
name: ace_right_arm_m
units: {length: m, angle: rad}

lengths:
  upper_arm: 0.300     # joint 1 -> joint 2, along -y of the upperarm frame
  forearm: 0.3112      # joint 4 -> joint 5, along -z of the forearm frame
  hand_reach: 0.124    # joint 6 -> ee_c, along -y of the wrist frame
  hand_drop: 0.0745    # joint 6 -> ee_c, along -z of the wrist frame

joints:
  - name: "1"
    type: revolute
    parent: base
    child: upperarm
    origin: {xyz: [0.00395993139, -0.055, -0.01477866514], rpy: [0, -pi/12, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi, velocity: 20}   # velocity: placeholder bound [rad/s]
  - name: "2"
    type: revolute
    parent: upperarm
    child: link_0
    origin: {xyz: [0, -upper_arm, 0], rpy: [-pi, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2, velocity: 20}   # velocity: placeholder bound [rad/s]
  - name: "3"
    type: revolute
    parent: link_0
    child: connection
    origin: {xyz: [0.0076, 0.01775, -0.0153], rpy: [pi/2, pi/2, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2, velocity: 20}   # velocity: placeholder bound [rad/s]
  - name: "4"
    type: revolute
    parent: connection
    child: forearm_right
    origin: {xyz: [0, 0.0255, 0.0205], rpy: [pi/2, -0.0112531978, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: 3*pi/2, velocity: 20}   # velocity: placeholder bound [rad/s]
  - name: "5"
    type: revolute
    parent: forearm_right
    child: link_1
    origin: {xyz: [0.0185, -0.0076, -forearm], rpy: [0, -pi/2, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2, velocity: 20}   # velocity: placeholder bound [rad/s]
  - name: "6"
    type: revolute
    parent: link_1
    child: wrist
    origin: {xyz: [-0.0074, 0.01775, -0.0153], rpy: [pi/2, pi/2, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2, velocity: 20}   # velocity: placeholder bound [rad/s]
  - name: ee
    type: fixed        # a dummy revolute joint with limits [0, 0] in the source design
    parent: wrist
    child: ee_c
    origin: {xyz: [0, -hand_reach, -hand_drop], rpy: [pi/2, 0, pi/2]}

tips:
  - name: ee_c
    link: ee_c
