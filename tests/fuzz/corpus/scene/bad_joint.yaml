bodies:
  - {name: a, shape: sphere, radius_m: 0.1}
joints:
  - {name: j, type: screw, bodies: [a]}
