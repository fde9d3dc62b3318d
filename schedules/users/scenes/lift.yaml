# The paper's lift (schedules/paper/scenes/lift.yaml) unstaged: the 5 cm cube lies on a flat
# table and the lift stands beside the table's far edge, its platform's top level with the
# table's (0.40 m). schedules/users/lift.yaml carries the cube onto it. Keys: docs/scenes.md.
# Nothing here is fitted to a grasp: no post, the default contact stiffness, and a platform
# as wide as a lift's floor (20 x 20 cm), so the fingers may touch it as they touch a table.
#
# The spring is the paper's: F = m_p g + k (x0 - x) - c v along z, m_p = 0.3 kg, x0 = 0.39 m,
# k = 30 N/m, c = 7.35 N s/m (critical with the cube on it); the 0.15 kg cube sinks it by
# m g / k = 49 mm, the end stop is 55 mm down. Explicit spring, stable: h^2 k / m + 2 h c / m
# = 0.0025 + 0.25 < 4.
materials:
  - {name: skin, mu: 1.0}
  - {name: wood, mu: 0.5}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: table, shape: box, size_m: [0.8, 0.6, 0.04], p_m: [0.45, -0.2, 0.38], material: wood}
  - {name: shaft, shape: box, size_m: [0.2, 0.2, 0.30], p_m: [0.45, 0.225, 0.15], material: wood}
bodies:
  - {name: cube, shape: box, size_m: [0.05, 0.05, 0.05], mass_kg: 0.15, p_m: [0.45, -0.1, 0.425],
     material: wood}
  - {name: platform, shape: box, size_m: [0.2, 0.2, 0.02], mass_kg: 0.3, p_m: [0.45, 0.225, 0.39],
     material: wood}
joints:
  - {name: lift, type: slider, bodies: [platform, world], axis: [0, 0, 1], limits: [-0.055, 0.05]}
springs:
  - {body: platform, axis: [0, 0, 1], counterbalance_kg: 0.3, k_N_m: 30, x0_m: 0.39, c_N_s_m: 7.35}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.20, -0.12, 0.55], rpy_deg: [90, 0, -90]}
