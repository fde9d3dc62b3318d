bodies:
  - {name: odd, shape: mesh, mesh: inverted.stl, p_m: [0, 0, 1]}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
