format: ace-model/1
name: gripper
units: {length: mm, angle: deg}
lengths: {palm: 80}
joints:
  - {name: wrist, type: continuous, parent: arm, child: hand, axis: [0, 0, 1], limits: {velocity: 90}}
  - {name: mount, type: fixed, parent: hand, child: palm, origin: {xyz: [0, 0, palm], rpy: [90, 0, 0]}}
  - {name: f1, type: prismatic, parent: palm, child: a, axis: [0, 1, 0],
     limits: {lower: 0, upper: 40, velocity: 200}}
  - {name: f2, type: prismatic, parent: palm, child: b, axis: [0, -1, 0],
     limits: {lower: 0, upper: 40, velocity: 200}, mimic: {joint: f1, multiplier: 1, offset: 0}}
tips:
  - {name: left, link: a}
  - {name: right, link: b, offset: {xyz: [0, 0, -palm]}}
