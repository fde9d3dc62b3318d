# The paper's ballistic-motion experiment (section 4.1, figure 3): three rubber balls, each
# resting on a post within reach of a right hand, and in front of them a running-bond wall of
# 38 light bricks standing on the ground. schedules/paper/throw.yaml grasps each ball in turn
# and throws it at the wall. Keys: docs/scenes.md.
#
# Each ball is the ball of schedules/scenes/grasp.yaml (radius, mass, material, centre 0.44 m
# high, 0.45 m ahead), so the closing posture fitted there grips it; the balls are 0.18 m apart
# in y, far enough that the hand closing on one clears its neighbours. A ball on a flat post
# top rolls away at the slightest push of the descending palm, so each post carries a seat of
# three 7 mm beads 20 mm from its axis: the ball rests on them 0.44 m high and needs a
# sideways push of about half its weight (tan 25 deg) to leave.
#
# The wall: 7 rows of 0.05 x 0.10 x 0.07 m bricks (density 250 kg/m^3, 88 g; half bricks end
# the odd rows), 0.5 m wide and 0.49 m high, its front face at x = 1.0 m. It falls asleep
# standing (docs/scenes.md, Sleeping) until a ball hits it.
materials:
  - {name: skin, mu: 1.0}
  - {name: wood, mu: 0.5}
  # ODE's bounce, not issue 19's default apex: the schedule's per-ball "index vibrates while it
  # holds" expectations hang on which fingers touch each held ball, which any change of the
  # balls' bounces reshuffles (with apex the index missed ball 3, or ball 2 at seeds 1 and 2;
  # with ODE's bounce it misses one at seeds 1 and 4 too). Kept as the paper ran it.
  - {name: rubber, mu: 0.8, restitution: 0.5, bounce_threshold_m_s: 0.2, bounce_model: ode}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: post1, shape: cylinder, radius_m: 0.02, length_m: 0.3945, p_m: [0.45, -0.18, 0.19725], material: wood}
  - {name: seat1_1, shape: sphere, radius_m: 0.007, p_m: [0.4600, -0.1627, 0.3975], material: wood}
  - {name: seat1_2, shape: sphere, radius_m: 0.007, p_m: [0.4300, -0.1800, 0.3975], material: wood}
  - {name: seat1_3, shape: sphere, radius_m: 0.007, p_m: [0.4600, -0.1973, 0.3975], material: wood}
  - {name: post2, shape: cylinder, radius_m: 0.02, length_m: 0.3945, p_m: [0.45, 0.0, 0.19725], material: wood}
  - {name: seat2_1, shape: sphere, radius_m: 0.007, p_m: [0.4600, 0.0173, 0.3975], material: wood}
  - {name: seat2_2, shape: sphere, radius_m: 0.007, p_m: [0.4300, 0.0000, 0.3975], material: wood}
  - {name: seat2_3, shape: sphere, radius_m: 0.007, p_m: [0.4600, -0.0173, 0.3975], material: wood}
  - {name: post3, shape: cylinder, radius_m: 0.02, length_m: 0.3945, p_m: [0.45, 0.18, 0.19725], material: wood}
  - {name: seat3_1, shape: sphere, radius_m: 0.007, p_m: [0.4600, 0.1973, 0.3975], material: wood}
  - {name: seat3_2, shape: sphere, radius_m: 0.007, p_m: [0.4300, 0.1800, 0.3975], material: wood}
  - {name: seat3_3, shape: sphere, radius_m: 0.007, p_m: [0.4600, 0.1627, 0.3975], material: wood}
bodies:
  - {name: ball1, shape: sphere, radius_m: 0.04, mass_kg: 0.15, p_m: [0.45, -0.18, 0.44], material: rubber}
  - {name: ball2, shape: sphere, radius_m: 0.04, mass_kg: 0.15, p_m: [0.45, 0.0, 0.44], material: rubber}
  - {name: ball3, shape: sphere, radius_m: 0.04, mass_kg: 0.15, p_m: [0.45, 0.18, 0.44], material: rubber}
  - {name: brick0_0, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.200, 0.035]}
  - {name: brick0_1, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.100, 0.035]}
  - {name: brick0_2, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.000, 0.035]}
  - {name: brick0_3, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.100, 0.035]}
  - {name: brick0_4, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.200, 0.035]}
  - {name: brick1_0, shape: box, size_m: [0.05, 0.05, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.225, 0.105]}
  - {name: brick1_1, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.150, 0.105]}
  - {name: brick1_2, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.050, 0.105]}
  - {name: brick1_3, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.050, 0.105]}
  - {name: brick1_4, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.150, 0.105]}
  - {name: brick1_5, shape: box, size_m: [0.05, 0.05, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.225, 0.105]}
  - {name: brick2_0, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.200, 0.175]}
  - {name: brick2_1, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.100, 0.175]}
  - {name: brick2_2, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.000, 0.175]}
  - {name: brick2_3, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.100, 0.175]}
  - {name: brick2_4, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.200, 0.175]}
  - {name: brick3_0, shape: box, size_m: [0.05, 0.05, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.225, 0.245]}
  - {name: brick3_1, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.150, 0.245]}
  - {name: brick3_2, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.050, 0.245]}
  - {name: brick3_3, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.050, 0.245]}
  - {name: brick3_4, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.150, 0.245]}
  - {name: brick3_5, shape: box, size_m: [0.05, 0.05, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.225, 0.245]}
  - {name: brick4_0, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.200, 0.315]}
  - {name: brick4_1, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.100, 0.315]}
  - {name: brick4_2, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.000, 0.315]}
  - {name: brick4_3, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.100, 0.315]}
  - {name: brick4_4, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.200, 0.315]}
  - {name: brick5_0, shape: box, size_m: [0.05, 0.05, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.225, 0.385]}
  - {name: brick5_1, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.150, 0.385]}
  - {name: brick5_2, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.050, 0.385]}
  - {name: brick5_3, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.050, 0.385]}
  - {name: brick5_4, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.150, 0.385]}
  - {name: brick5_5, shape: box, size_m: [0.05, 0.05, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.225, 0.385]}
  - {name: brick6_0, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.200, 0.455]}
  - {name: brick6_1, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, -0.100, 0.455]}
  - {name: brick6_2, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.000, 0.455]}
  - {name: brick6_3, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.100, 0.455]}
  - {name: brick6_4, shape: box, size_m: [0.05, 0.1, 0.07], density_kg_m3: 250, material: wood, p_m: [1.025, 0.200, 0.455]}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.3903, -0.1694, 0.62], rpy_deg: [90, 0, -90]}
