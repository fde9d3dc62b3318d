# A right hand over a block on the ground, for the simulated hand (schedules/hand_sim.yaml):
# its index presses the block's top. The block is static: the press is the hand's to give.
# Keys: docs/scenes.md.
materials:
  - {name: skin, mu: 1.0}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
  - {name: block, shape: box, size_m: [0.24, 0.24, 0.10], p_m: [0.40, 0.00, 0.05]}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.40, 0.00, 0.40]}
