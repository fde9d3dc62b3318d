bodies:
  - &b {name: a, shape: sphere, radius_m: 0.1}
  - {<<: *b, name: b}
static: [{name: p, shape: plane, normal: [0, 0, 0]}]
