format: ace-rt/workspace-calibration/1
arm: right
ro///////////////bot: "xarm7 preset"
samples: 1200
position_min: [-0.2, -.03, -5.1]
position_max: [0.3, 0.25,.4]
rotation_min: [-0.2, -0.8, -1.5]   # rad, roll pitch yaw
rotation_max: [1.1, 0.9, 1.4]
robot_center: [0.4, 0, 0.3]
robot_radius: 0.751
