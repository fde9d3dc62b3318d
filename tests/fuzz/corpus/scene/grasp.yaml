# A cube and a ball, each on a slim post so that the fingers can close around it, within reach
# of a right hand: the grasping schedule (schedules/grasp.yaml) picks each up, carries it and
# throws it. Keys: docs/scenes.md.
materials:
  - {name: skin, mu: 1.0}
  - {name: wood, mu: 0.5}
  - {name: rubber, mu: 0.8, restitution: 0.5, bounce_threshold_m_s: 0.2}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: cube_post, shape: cylinder, radius_m: 0.015, length_m: 0.4, p_m: [0.45, -0.15, 0.2],
     material: wood}
  - {name: ball_post, shape: cylinder, radius_m: 0.015, length_m: 0.4, p_m: [0.45, 0.15, 0.2],
     material: wood}
bodies:
  - {name: cube, shape: box, size_m: [0.05, 0.05, 0.05], mass_kg: 0.15, p_m: [0.45, -0.15, 0.425],
     material: wood}
  - {name: ball, shape: sphere, radius_m: 0.04, mass_kg: 0.15, p_m: [0.45, 0.15, 0.44],
     material: rubber}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.3903, -0.1394, 0.60], rpy_deg: [90, 0, -90]}
