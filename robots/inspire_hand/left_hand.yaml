# Inspire RH56 hand, left: kinematic model for hand retargeting
#
# Every finger hangs off the palm; the five fingertip frames are the tips. FK results are
# in the root link `base`, the origin of every retargeting vector: +z from the wrist to
# the fingertips, flexion toward +x (the operator/MANO frame of the hand tracker).
# Mimic joints follow their leader (value = multiplier * leader + offset); only the
# leaders are actuated. Velocity limits are the hand description's values.
format: ace-model/1
name: inspire_hand_left
units: {length: m, angle: rad}

joints:
  - name: base_joint
    type: fixed
    parent: base
    child: hand_base_link
    origin: {xyz: [0, 0, 0], rpy: [-1.5707963, 0, 3.14159]}
  - name: thumb_proximal_yaw_joint
    type: revolute
    parent: hand_base_link
    child: thumb_proximal_base
    origin: {xyz: [-0.01696, -0.0691, 0.02045], rpy: [1.5708, -1.5708, 0]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 1.308, velocity: 0.5}
  - name: thumb_proximal_pitch_joint
    type: revolute
    parent: thumb_proximal_base
    child: thumb_proximal
    origin: {xyz: [0.0099867, 0.0098242, -0.0089], rpy: [-1.5708, 0, 0.16939]}
    axis: [0, 0, -1]
    limits: {lower: 0, upper: 0.6, velocity: 0.5}
  - name: thumb_intermediate_joint
    type: revolute
    parent: thumb_proximal
    child: thumb_intermediate
    origin: {xyz: [0.04407, -0.034553, -0.0008], rpy: [0, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: 0, upper: 0.8, velocity: 0.5}
    mimic: {joint: thumb_proximal_pitch_joint, multiplier: 1.334, offset: 0}
  - name: thumb_distal_joint
    type: revolute
    parent: thumb_intermediate
    child: thumb_distal
    origin: {xyz: [0.020248, -0.010156, -0.0012], rpy: [0, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: 0, upper: 0.4, velocity: 0.5}
    mimic: {joint: thumb_proximal_pitch_joint, multiplier: 0.667, offset: 0}
  - name: index_proximal_joint
    type: revolute
    parent: hand_base_link
    child: index_proximal
    origin: {xyz: [0.00028533, -0.13653, 0.032268], rpy: [-0.034907, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: 0, upper: 1.47, velocity: 0.5}
  - name: index_intermediate_joint
    type: revolute
    parent: index_proximal
    child: index_intermediate
    origin: {xyz: [-0.0026138, -0.032026, -0.001], rpy: [0, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: -0.04545, upper: 1.56, velocity: 0.5}
    mimic: {joint: index_proximal_joint, multiplier: 1.06399, offset: -0.04545}
  - name: middle_proximal_joint
    type: revolute
    parent: hand_base_link
    child: middle_proximal
    origin: {xyz: [0.00028533, -0.1371, 0.01295], rpy: [0, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: 0, upper: 1.47, velocity: 0.5}
  - name: middle_intermediate_joint
    type: revolute
    parent: middle_proximal
    child: middle_intermediate
    origin: {xyz: [-0.0024229, -0.032041, -0.001], rpy: [0, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: -0.04545, upper: 1.56, velocity: 0.5}
    mimic: {joint: middle_proximal_joint, multiplier: 1.06399, offset: -0.04545}
  - name: ring_proximal_joint
    type: revolute
    parent: hand_base_link
    child: ring_proximal
    origin: {xyz: [0.00028533, -0.13691, -0.0062872], rpy: [0.05236, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: 0, upper: 1.47, velocity: 0.5}
  - name: ring_intermediate_joint
    type: revolute
    parent: ring_proximal
    child: ring_intermediate
    origin: {xyz: [-0.0024229, -0.032041, -0.001], rpy: [0, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: -0.04545, upper: 1.56, velocity: 0.5}
    mimic: {joint: ring_proximal_joint, multiplier: 1.06399, offset: -0.04545}
  - name: pinky_proximal_joint
    type: revolute
    parent: hand_base_link
    child: pinky_proximal
    origin: {xyz: [0.00028533, -0.13571, -0.025488], rpy: [0.10472, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: 0, upper: 1.47, velocity: 0.5}
  - name: pinky_intermediate_joint
    type: revolute
    parent: pinky_proximal
    child: pinky_intermediate
    origin: {xyz: [-0.0024229, -0.032041, -0.001], rpy: [0, 0, 0]}
    axis: [0, 0, -1]
    limits: {lower: -0.04545, upper: 1.56, velocity: 0.5}
    mimic: {joint: pinky_proximal_joint, multiplier: 1.06399, offset: -0.04545}
  - name: thumb_tip_joint
    type: fixed
    parent: thumb_distal
    child: thumb_tip
    origin: {xyz: [0.0202, -0.014, -0.006], rpy: [0, 0, 0]}
  - name: index_tip_joint
    type: fixed
    parent: index_intermediate
    child: index_tip
    origin: {xyz: [-0.0008, -0.045, -0.005], rpy: [0, 0, 0]}
  - name: middle_tip_joint
    type: fixed
    parent: middle_intermediate
    child: middle_tip
    origin: {xyz: [-0.001, -0.048, -0.005], rpy: [0, 0, 0]}
  - name: ring_tip_joint
    type: fixed
    parent: ring_intermediate
    child: ring_tip
    origin: {xyz: [-0.0008, -0.045, -0.005], rpy: [0, 0, 0]}
  - name: pinky_tip_joint
    type: fixed
    parent: pinky_intermediate
    child: pinky_tip
    origin: {xyz: [-0.0008, -0.037, -0.005], rpy: [0, 0, 0]}

tips:
  - {name: thumb_tip, link: thumb_tip}
  - {name: index_tip, link: index_tip}
  - {name: middle_tip, link: middle_tip}
  - {name: ring_tip, link: ring_tip}
  - {name: pinky_tip, link: pinky_tip}
  - {name: palm, link: base}   # origin of the retargeting vectors
