# Ability Hand (PSYONIC), left: kinematic model for hand retargeting
#
# Every finger hangs off the palm; the five fingertip frames are the tips. FK results are
# in the root link `base_link`, the origin of every retargeting vector: +z from the wrist to
# the fingertips, flexion toward +x (the operator/MANO frame of the hand tracker).
# Mimic joints follow their leader (value = multiplier * leader + offset); only the
# leaders are actuated. Velocity limits are the hand description's values.
format: ace-model/1
name: ability_hand_left
units: {length: m, angle: rad}

joints:
  - name: base_joint
    type: fixed
    parent: base_link
    child: base
    origin: {xyz: [0, 0, 0], rpy: [0, 0, -1.57079]}
  - name: wrist2thumb
    type: fixed
    parent: base
    child: thumb_base
    origin: {xyz: [0.0240476665, 0.00378124745, 0.03232964923], rpy: [3.14148426, 0.08848813, 3.14036612]}
  - name: thumb_q1
    type: revolute
    parent: thumb_base
    child: thumb_L1
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 3.330437]}
    axis: [0, 0, 1]
    limits: {lower: -2.0943951, upper: 0, velocity: 40.338888721}
  - name: thumb_q2
    type: revolute
    parent: thumb_L1
    child: thumb_L2
    origin: {xyz: [0.0278283501, 0, -0.0147507], rpy: [4.45058959259, 0, 0]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.0943951, velocity: 8.0677777442}
  - name: thumb_tip_joint
    type: fixed
    parent: thumb_L2
    child: thumb_tip
    origin: {xyz: [0.065, 0.016, 0], rpy: [0, 0, 0]}
  - name: index_q1
    type: revolute
    parent: thumb_base
    child: index_L1
    origin: {xyz: [-0.00949, -0.01304, -0.06295], rpy: [-1.98205, 1.284473, -2.090591]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.0943951, velocity: 8.0677777442}
  - name: index_q2
    type: revolute
    parent: index_L1
    child: index_L2
    origin: {xyz: [0.038472723, 0.003257695, 0], rpy: [0, 0, 0.084474]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.6586, velocity: 8.0677777442}
    mimic: {joint: index_q1, multiplier: 1.05851325, offset: 0.72349796}
  - name: index_tip_joint
    type: fixed
    parent: index_L2
    child: index_tip
    origin: {xyz: [0.035, -0.018, 0], rpy: [0, 0, 0]}
  - name: middle_q1
    type: revolute
    parent: thumb_base
    child: middle_L1
    origin: {xyz: [0.009653191, -0.015310271, -0.067853949], rpy: [-1.860531, 1.308458, -1.896217]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.0943951, velocity: 8.0677777442}
  - name: middle_q2
    type: revolute
    parent: middle_L1
    child: middle_L2
    origin: {xyz: [0.038472723, 0.003257695, 0], rpy: [0, 0, 0.084474]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.6586, velocity: 8.0677777442}
    mimic: {joint: middle_q1, multiplier: 1.05851325, offset: 0.72349796}
  - name: middle_tip_joint
    type: fixed
    parent: middle_L2
    child: middle_tip
    origin: {xyz: [0.035, -0.018, 0], rpy: [0, 0, 0]}
  - name: ring_q1
    type: revolute
    parent: thumb_base
    child: ring_L1
    origin: {xyz: [0.02995426, -0.014212492, -0.067286105], rpy: [-1.716598, 1.321452, -1.675862]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.0943951, velocity: 8.0677777442}
  - name: ring_q2
    type: revolute
    parent: ring_L1
    child: ring_L2
    origin: {xyz: [0.038472723, 0.003257695, 0], rpy: [0, 0, 0.084474]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.6586, velocity: 8.0677777442}
    mimic: {joint: ring_q1, multiplier: 1.05851325, offset: 0.72349796}
  - name: ring_tip_joint
    type: fixed
    parent: ring_L2
    child: ring_tip
    origin: {xyz: [0.035, -0.018, 0], rpy: [0, 0, 0]}
  - name: pinky_q1
    type: revolute
    parent: thumb_base
    child: pinky_L1
    origin: {xyz: [0.049521293, -0.011004583, -0.063029065], rpy: [-1.76511, 1.32222, -1.658383]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.0943951, velocity: 8.0677777442}
  - name: pinky_q2
    type: revolute
    parent: pinky_L1
    child: pinky_L2
    origin: {xyz: [0.038472723, 0.003257695, 0], rpy: [0, 0, 0.084474]}
    axis: [0, 0, 1]
    limits: {lower: 0, upper: 2.6586, velocity: 8.0677777442}
    mimic: {joint: pinky_q1, multiplier: 1.05851325, offset: 0.72349796}
  - name: pinky_tip_joint
    type: fixed
    parent: pinky_L2
    child: pinky_tip
    origin: {xyz: [0.035, -0.018, 0], rpy: [0, 0, 0]}

tips:
  - {name: thumb_tip, link: thumb_tip}
  - {name: index_tip, link: index_tip}
  - {name: middle_tip, link: middle_tip}
  - {name: ring_tip, link: ring_tip}
  - {name: pinky_tip, link: pinky_tip}
  - {name: palm, link: base_link}   # origin of the retargeting vectors
