format: ace-model/1
name: broken
units: {length: m, angle: rad}
joints:
  - name: j
    type: hinge
    parent: base
    child: l
    axis: [0, 0, 0]
    limits: {lower: 2, upper: 1, velocity: -1}
    mimic: {joint: nobody}
tips: [{name: t, link: l}]
