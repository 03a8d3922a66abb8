# Two xArm7 arms with PSYONIC Ability hands, normal mode (paper Fig. 4, Dual-Arm+Hands).
# Runs on the in-process xArm mock controllers; configs/xarm7_ability-hw.yaml drives the real
# arms over TCP (robot.backend: xarm; docs/run.md, docs/robots.md section 5).
platform: xarm7_ability
loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 250}
exo:
  source: emulator
  left: {model: robots/exo/left_arm.yaml, motion_seed: 11}
  right: {model: robots/exo/right_arm.yaml, motion_seed: 12}
hand: {source: scripted, script_phase_s: 2.0}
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
    host: 192.168.1.210
  right:
    model: robots/xarm7/xarm7.yaml
    base_position: [0.0, -0.4, 0.0]
    end_effector: ability_hand
    host: 192.168.1.211
telemetry: {file: build/ace-run-latency.txt}
