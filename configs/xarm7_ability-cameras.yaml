# Two xArm7 arms with Ability hands, normal mode, the operator's hands seen by two real wrist
# cameras (V4L2) and tracked live; the exoskeleton is emulated and the arms are the in-process
# xArm mock controllers, so the cameras can be tried without the robot. Find the devices with
# `ace camera list` (docs/camera.md); a missing one stops the run before it starts.
platform: xarm7_ability
loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 250}
exo:
  source: emulator
  left: {model: robots/exo/left_arm.yaml, motion_seed: 11}
  right: {model: robots/exo/right_arm.yaml, motion_seed: 12}
hand:
  source: camera
  model: full
  threads: 1
  left: {device: /dev/video2, size: 640x480, fps: 30, format: mjpeg}
  right: {device: /dev/video0, size: 640x480, fps: 30, format: mjpeg}
mapping:
  preset: xarm_ability
  mode: normal
  hold_cycles: 1000
  ramp_cycles: 500
robot:
  backend: xarm_mock
  velocity_scale: 0.5
  max_acceleration: 20
  watchdog_ms: 50
  left:
    model: robots/xarm7/xarm7.yaml
    base_position: [0.0, 0.4, 0.0]
    end_effector: ability_hand
  right:
    model: robots/xarm7/xarm7.yaml
    base_position: [0.0, -0.4, 0.0]
    end_effector: ability_hand
telemetry: {file: build/ace-run-latency.txt}
