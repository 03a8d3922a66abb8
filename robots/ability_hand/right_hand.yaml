# Ability Hand (PSYONIC), right: kinematic model for hand retargeting
#
# Every finger hangs off the palm; the five fingertip frames are the tips. FK results are
# in the root link `base_link`, the origin of every retargeting vector: +z from the wrist to
# the fingertips, flexion toward +x (the operator/MANO frame of the hand tracker).
# Mimic joints follow their leader (value = multiplier * leader + offset); only the
# leaders are actuated. Velocity limits are the hand description's values.
format: ace-model/1
name: ability_hand_right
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
    origin: {xyz: [-0.0240476665, 0.00378124745, 0.03232964923], rpy: [3.14148426, -0.08848813, -3.14036612]}
  - name: thumb_q1
    type: revolute
    parent: thumb_base
    child: thumb_L1
    origin: {xyz: [0, 0, 0], rpy: [3.14159265359, 0, -0.18884434641]}
    axis: [0, 0, 1]
    limits: {lower: -2.0943951, upper: 0, velocity: 40.338888721}
  - name: thumb_q2
    type: revolute
    parent: thumb_L1
    child: thumb_L2
    origin: {xyz: [0.0278283501, 1.74365107458e-19, 0.0147507], rpy: [1.83259571459, 0, 5.36652060552e-18]}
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
    origin: {xyz: [0.00949, -0.01304, -0.06295], rpy: [-1.15954265359, 1.284473, -1.05100165359]}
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
    origin: {xyz: [-0.009653191, -0.015310271, -0.067853949], rpy: [-1.28106165359, 1.308458, -1.24537565359]}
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
    origin: {xyz: [-0.02995426, -0.014212492, -0.067286105], rpy: [-1.42499465359, 1.321452, -1.46573065359]}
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
    origin: {xyz: [-0.049521293, -0.011004583, -0.063029065], rpy: [-1.37648265359, 1.32222, -1.48320965359]}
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
