# A right hand over a block on the ground: the hand-only schedule (schedules/hand.yaml) presses
# each fingertip on the block's top in turn. The block is static, so a press pushes nothing and
# its depth is exactly what the hand's pose gives. Keys: docs/scenes.md.
materials:
  - {name: skin, mu: 1.0}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
  - {name: block, shape: box, size_m: [0.24, 0.24, 0.10], p_m: [0.40, 0.00, 0.05]}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.30, 0.10, 0.45]}
