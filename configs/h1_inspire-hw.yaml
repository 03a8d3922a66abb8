# h1_inspire.yaml on an H1-class arm: MIT-mode joint motors on SocketCAN (one interface per
# arm; bring it up with `ip link set can0 up type can bitrate 1000000`) and an Inspire hand on
# an RS485 adapter. Motor ids, signs and offsets are the arm's own: read them off the motors,
# then rehearse with `ace emu can-arm --if vcan0 --motors 1,2,3,4` and `ace emu inspire`
# (docs/robots.md section 6). A stock H1 speaks DDS instead; this backend does not.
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
  backend: h1_can
  velocity_scale: 0.25
  enable_threshold: 0.1
  left:
    model: robots/h1/left_arm.yaml
    end_effector: inspire_hand
    # Joint order: shoulder pitch, roll, yaw, elbow. motor = sign * joint + offset.
    can: {interface: can0, motor_ids: [1, 2, 3, 4], signs: [1, 1, 1, 1],
          offsets: [0, 0, 0, 0], kp: 20, kd: 1, damping_kd: 1, stale_after_ms: 20}
    hand: {device: /dev/serial/by-id/usb-inspire_left-if00-port0, baud: 115200, id: 1,
           framing: protocol_a}
  right:
    model: robots/h1/right_arm.yaml
    end_effector: inspire_hand
    can: {interface: can1, motor_ids: [1, 2, 3, 4], signs: [1, 1, 1, 1],
          offsets: [0, 0, 0, 0], kp: 20, kd: 1, damping_kd: 1, stale_after_ms: 20}
    hand: {device: /dev/serial/by-id/usb-inspire_right-if00-port0, baud: 115200, id: 1,
           framing: protocol_a}
