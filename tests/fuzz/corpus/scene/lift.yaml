# The paper's virtual lift (section 4.3): the blue cube on a slim post and, 27 cm to its left,
# a red platform on a vertical slider joint over its (static) shaft, held at its start by a
# spring preloaded with the platform's weight. Used by schedules/paper/lift.yaml, which
# derives its expectations from these numbers; keys: docs/scenes.md.
#
# The spring: F = m_p g + k (x0 - x) - c v along z, m_p = 0.3 kg, x0 = 0.39 m (the platform's
# centre at the start), k = 30 N/m, c = 7.35 N s/m (critical with the cube on it). A 0.15 kg
# load sinks it by m g / k = 49 mm. The slider's end stop, 55 mm down, is a lift's buffer:
# past the loaded rest, so it does not touch the sink, and it holds the platform when the
# hand presses the cube down to grasp it again. Explicit spring, stable: h^2 k / m + 2 h c / m
# = 0.0025 + 0.25 < 4.
#
# The skin-wood pair is soft, as a finger pad is: ODE's contact stiffness ERP / (h CFM) =
# 0.2 / (0.005 * 1e-2) = 4000 N/m (4 N per mm of press) instead of 4e6 N/m at the default
# CFM 1e-5; with rigid contacts the simulated tracker's noise (0.8 mm per sample) rattles
# the cube between the palm and the platform when it is grasped there.
materials:
  - {name: skin, mu: 1.0}
  - {name: wood, mu: 0.5}
pairs:
  - {materials: [skin, wood], soft_cfm: 1e-2}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: cube_post, shape: cylinder, radius_m: 0.015, length_m: 0.4, p_m: [0.45, -0.15, 0.2],
     material: wood}
  - {name: shaft, shape: box, size_m: [0.10, 0.03, 0.30], p_m: [0.415, 0.12, 0.15], material: wood}
bodies:
  - {name: cube, shape: box, size_m: [0.05, 0.05, 0.05], mass_kg: 0.15, p_m: [0.45, -0.15, 0.425],
     material: wood}
  - {name: platform, shape: box, size_m: [0.10, 0.03, 0.02], mass_kg: 0.3, p_m: [0.415, 0.12, 0.39],
     material: wood}
joints:
  - {name: lift, type: slider, bodies: [platform, world], axis: [0, 0, 1], limits: [-0.055, 0.05]}
springs:
  - {body: platform, axis: [0, 0, 1], counterbalance_kg: 0.3, k_N_m: 30, x0_m: 0.39, c_N_s_m: 7.35}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.3903, -0.1394, 0.60], rpy_deg: [90, 0, -90]}
