# A falling sphere, the Stanford bunny (a triangle mesh) dropped on its side, a thrown sphere, a running-bond wall of 55 boxes, on the ground.
# Used by schedules/physics.yaml; every key is explained in docs/scenes.md.
materials:
  - {name: default, mu: 0.5}
  - {name: rubber, mu: 0.8, restitution: 0.5, bounce_threshold_m_s: 0.2}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
bodies:
  - {name: drop, shape: sphere, radius_m: 0.1, mass_kg: 1, material: rubber, p_m: [-1, 1, 1.5]}
  - {name: bunny, shape: mesh, mesh: cube.ply,
     density_kg_m3: 500, p_m: [-1, -1, 0.5], rpy_deg: [90, 0, 0]}
  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 2, material: rubber, p_m: [-3, 0, 0.6],
     v_m_s: [7, 0, 1.5]}
  - {name: b0_0, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0, 0, 0.05]}
  - {name: b0_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.2, 0, 0.05]}
  - {name: b0_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.4, 0, 0.05]}
  - {name: b0_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.6, 0, 0.05]}
  - {name: b0_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.8, 0, 0.05]}
  - {name: b1_0, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [-0.05, 0, 0.15]}
  - {name: b1_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.1, 0, 0.15]}
  - {name: b1_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.3, 0, 0.15]}
  - {name: b1_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.5, 0, 0.15]}
  - {name: b1_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.7, 0, 0.15]}
  - {name: b1_5, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [0.85, 0, 0.15]}
  - {name: b2_0, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0, 0, 0.25]}
  - {name: b2_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.2, 0, 0.25]}
  - {name: b2_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.4, 0, 0.25]}
  - {name: b2_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.6, 0, 0.25]}
  - {name: b2_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.8, 0, 0.25]}
  - {name: b3_0, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [-0.05, 0, 0.35]}
  - {name: b3_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.1, 0, 0.35]}
  - {name: b3_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.3, 0, 0.35]}
  - {name: b3_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.5, 0, 0.35]}
  - {name: b3_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.7, 0, 0.35]}
  - {name: b3_5, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [0.85, 0, 0.35]}
  - {name: b4_0, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0, 0, 0.45]}
  - {name: b4_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.2, 0, 0.45]}
  - {name: b4_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.4, 0, 0.45]}
  - {name: b4_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.6, 0, 0.45]}
  - {name: b4_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.8, 0, 0.45]}
  - {name: b5_0, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [-0.05, 0, 0.55]}
  - {name: b5_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.1, 0, 0.55]}
  - {name: b5_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.3, 0, 0.55]}
  - {name: b5_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.5, 0, 0.55]}
  - {name: b5_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.7, 0, 0.55]}
  - {name: b5_5, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [0.85, 0, 0.55]}
  - {name: b6_0, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0, 0, 0.65]}
  - {name: b6_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.2, 0, 0.65]}
  - {name: b6_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.4, 0, 0.65]}
  - {name: b6_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.6, 0, 0.65]}
  - {name: b6_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.8, 0, 0.65]}
  - {name: b7_0, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [-0.05, 0, 0.75]}
  - {name: b7_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.1, 0, 0.75]}
  - {name: b7_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.3, 0, 0.75]}
  - {name: b7_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.5, 0, 0.75]}
  - {name: b7_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.7, 0, 0.75]}
  - {name: b7_5, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [0.85, 0, 0.75]}
  - {name: b8_0, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0, 0, 0.85]}
  - {name: b8_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.2, 0, 0.85]}
  - {name: b8_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.4, 0, 0.85]}
  - {name: b8_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.6, 0, 0.85]}
  - {name: b8_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.8, 0, 0.85]}
  - {name: b9_0, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [-0.05, 0, 0.95]}
  - {name: b9_1, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.1, 0, 0.95]}
  - {name: b9_2, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.3, 0, 0.95]}
  - {name: b9_3, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.5, 0, 0.95]}
  - {name: b9_4, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [0.7, 0, 0.95]}
  - {name: b9_5, shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [0.85, 0, 0.95]}
