format: ace-model/1
name: one
units: {length: m, angle: rad}
joints:
  - {name: j, type: revolute, parent: base, child: l, axis: [0, 0, 1],
     limits: {lower: -pi/2, upper: pi/2, velocity: 1}}
tips:
  - {name: t, link: l, offset: {xyz: [0.1, 0, 0], rpy: [0, 0, pi]}}
