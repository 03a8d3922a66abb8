# A stock Unitree H1 (4-joint arms, unitree_go messages) with Inspire hands, over DDS: both arms
# through rt/arm_sdk, blended with the robot's own controller (the weight ramps up on enable and
# down on stop or e-stop), measured joints from rt/lowstate, the hands through Unitree's Inspire
# service (rt/inspire/cmd, rt/inspire/state). docs/unitree-h1.md: the network (host on
# 192.168.123.0/24, e.g. 192.168.123.99), the interface, CYCLONEDDS_URI, link loss, ROS 2.
# Rehearse without the robot: `ace emu h1` (loopback) and robot.h1_dds.loopback: true.
platform: h1_inspire
loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 500}
exo:
  source: serial
  left: {model: robots/exo/left_arm.yaml, port: /dev/serial/by-id/usb-FTDI_left-if00-port0}
  right: {model: robots/exo/right_arm.yaml, port: /dev/serial/by-id/usb-FTDI_right-if00-port0}
hand: {source: scripted}
mapping:
  preset: h1_inspire
  mode: normal
robot:
  backend: h1_dds
  velocity_scale: 0.25
  enable_threshold: 0.1
  left: {model: robots/h1/left_arm.yaml, end_effector: inspire_hand}
  right: {model: robots/h1/right_arm.yaml, end_effector: inspire_hand}
  h1_dds:
    family: go            # stock H1; hg for the H1-2 (7-joint arms: other arm models)
    domain: 0             # the robot's domain
    interface: eth0       # the NIC on the robot's LAN (192.168.123.0/24)
    loopback: false
    command: arm_sdk      # lowcmd_debug_mode only with the robot hanging in debug mode
    publish_rate_hz: 500
    ramp_up_s: 1.0
    ramp_down_s: 1.0
    state_timeout_ms: 100
    state_crc: reject     # count: accept rt/lowstate samples whose CRC is empty or wrong
    hand_timeout_ms: 500
    hold_waist: true
    # Unitree's arm_sdk example: kp 60, kd 1.5; mode 0x01 (1) for the arm joints.
    left: {kp: [60, 60, 60, 60], kd: [1.5, 1.5, 1.5, 1.5], mode: [1, 1, 1, 1]}
    right: {kp: [60, 60, 60, 60], kd: [1.5, 1.5, 1.5, 1.5], mode: [1, 1, 1, 1]}
# The run's state on ROS 2 topics (docs/ros2.md). A domain other than the robot's keeps the lab's
# ROS graph away from rt/lowcmd and rt/arm_sdk; on the robot's domain, ros2.interface must be
# robot.h1_dds's.
ros2:
  enabled: false
  namespace: /ace
  domain: 7
