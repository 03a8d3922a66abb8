# xarm7_ability.yaml on the real arms: the xArm7 backend over TCP (control port 502, reports on
# 30003) to each control box. Check the addresses, rehearse against `ace emu xarm` first
# (docs/robots.md section 5) and keep the e-stop in reach. The Ability hands are separate
# devices; their targets are limited by the chain but not sent by this backend.
platform: xarm7_ability
loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 250}
exo:
  source: serial
  left: {model: robots/exo/left_arm.yaml, port: /dev/serial/by-id/usb-FTDI_left-if00-port0}
  right: {model: robots/exo/right_arm.yaml, port: /dev/serial/by-id/usb-FTDI_right-if00-port0}
hand: {source: scripted}
mapping:
  preset: xarm_ability
  mode: normal
  hold_cycles: 1000
  ramp_cycles: 500
robot:
  backend: xarm
  velocity_scale: 0.25
  max_acceleration: 10
  enable_threshold: 0.1  # [rad] match the exoskeleton to the arm before the start
  watchdog_ms: 50
  left:
    model: robots/xarm7/xarm7.yaml
    base_position: [0.0, 0.4, 0.0]
    end_effector: ability_hand
    host: 192.168.1.210
    control_port: 502
    report_port: 30003
  right:
    model: robots/xarm7/xarm7.yaml
    base_position: [0.0, -0.4, 0.0]
    end_effector: ability_hand
    host: 192.168.1.211
    control_port: 502
    report_port: 30003
# The run's state on ROS 2 topics and an e-stop topic (docs/ros2.md); `ace run --ros2` turns
# them on without editing this file.
ros2: {enabled: false, namespace: /ace, domain: 0}
telemetry: {file: build/ace-run-latency.txt}
