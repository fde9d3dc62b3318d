# A light cylinder lying on a flat table across the reach (its axis along y), and a right hand
# resting above the table's near edge: schedules/users/roll_sim.yaml pinches it across its axis,
# lifts it and rolls it between thumb and index about its own axis (issue 18 item 3). Keys:
# docs/scenes.md. The table and the hand are cube_table.yaml's; nothing is fitted to a grasp.
# The cylinder is a fat marker: 25 mm across, 100 mm long, 10 g of foam (mu 1.0, the cube's of
# scenes/roll_cube.yaml). Skin's spin_resistance_m 0.003 is a fingertip's torsional friction, as
# in roll_cube.yaml (tests/models/users/roll_pinch_test.cpp).
materials:
  - {name: skin, mu: 1.0, spin_resistance_m: 0.003}
  - {name: wood, mu: 0.5}
  - {name: foam, mu: 1.0, rolling_resistance_m: 0.001}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: table, shape: box, size_m: [0.8, 1.0, 0.04], p_m: [0.45, 0.0, 0.38], material: wood}
bodies:
  - {name: marker, shape: capsule, radius_m: 0.0125, length_m: 0.075, mass_kg: 0.01,
     p_m: [0.45, 0.0, 0.4125], rpy_deg: [-90, 0, 0], material: foam}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.20, -0.02, 0.55], rpy_deg: [90, 0, -90]}
