gravity_m_s2: [0, 0, -9.81]
materials:
  - {name: rubber, mu: 1.2, restitution: 0.3, soft_erp: 0.3, soft_cfm: 1e-4, max_contacts: 4}
  - {name: steel, mu: 0.3, bounce_threshold_m_s: 0.2}
pairs:
  - {materials: [rubber, steel], mu: 0.8}
bodies:
  - {name: ball, shape: sphere, radius_m: 0.05, mass_kg: 0.2, p_m: [0, 0, 0.5], material: rubber,
     v_m_s: [1, 0, 0], w_rad_s: [0, 0, 3]}
  - {name: crate, shape: box, size_m: [0.1, 0.2, 0.3], density_kg_m3: 500, p_m: [0.3, 0, 0.2],
     q: [1, 0, 0, 0]}
  - {name: pill, shape: capsule, radius_m: 0.02, length_m: 0.1, p_m: [0, 0.3, 0.2], rpy_deg: [90, 0, 0]}
  - {name: can, shape: cylinder, radius_m: 0.03, length_m: 0.12, p_m: [0, -0.3, 0.2], kinematic: true}
  - {name: block, shape: mesh, mesh: cube.obj, mesh_scale: 0.1, p_m: [0.5, 0.5, 0.3], region: index}
  - {name: door, shape: box, size_m: [0.5, 0.02, 1], p_m: [1, 0, 0.5]}
  - {name: slide, shape: box, size_m: [0.1, 0.1, 0.1], p_m: [-1, 0, 0.5]}
hands:
  - {name: hand, side: left, length_m: 0.2, breadth_m: 0.09, material: rubber, p_m: [0, 0, 1]}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], offset_m: 0, material: steel}
  - {name: shelf, shape: box, size_m: [1, 0.3, 0.02], p_m: [0, 1, 0.4]}
  - {name: room, shape: model, mesh: models/cube.wrl, mesh_scale: 2, p_m: [5, 5, 0]}
joints:
  - {name: hinge, type: hinge, bodies: [door, world], axis: [0, 0, 1], anchor_m: [0.75, 0, 0.5],
     limits: [-1.5, 1.5], motor: {velocity: 0.5, max_force: 2}, spring: {k: 10, c: 0.1, x0: 0}}
  - {name: rail, type: slider, bodies: [slide], axis: [1, 0, 0], limits: [-0.2, 0.2],
     spring: {k: 5}}
  - {name: glue, type: fixed, bodies: [pill, can]}
  - {name: knot, type: ball, bodies: [crate, ball], anchor_m: [0.2, 0, 0.3]}
springs:
  - {body: ball, axis: [0, 0, 1], counterbalance_kg: 0.2, k_N_m: 3, x0_m: 0.5, c_N_s_m: 0.1}
  - {body: crate, axis: [1, 0, 0], force0_N: 1}
no_collide:
  - [ball, crate]
  - [hand_palm, shelf]
