# A light 5 cm foam cube on a flat table, and a right hand resting above the table's near edge:
# schedules/users/roll_cube_sim.yaml pinches it, lifts it and rolls it between thumb and index.
# Keys: docs/scenes.md. The table and the hand are cube_table.yaml's; nothing is fitted to a
# grasp. The cube is 10 g with mu 1.0 (skin on foam: the pair's mean 1.0): at 0.15 kg of wood
# (cube_table's) no pinch held by friction alone lifted it (issue 18 item 3, docs/users.md Roll).
# Skin's spin_resistance_m 0.003 is a fingertip's torsional friction, gamma = (2/3) mu a for a
# 5 mm contact patch (docs/grasp.md), the classifier's torsional_friction_m in roll_cube_sim.yaml: a
# two-finger pinch has nothing else against the cube pivoting about the line through its two
# contacts (tests/models/users/roll_pinch_test.cpp). Users 10001-10100 (development seeds): 0 of
# 100 (docs/users.md "Roll", docs/experiments.md "Dextrous roll").
materials:
  - {name: skin, mu: 1.0, spin_resistance_m: 0.003}
  - {name: wood, mu: 0.5}
  - {name: foam, mu: 1.0}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: table, shape: box, size_m: [0.8, 1.0, 0.04], p_m: [0.45, 0.0, 0.38], material: wood}
bodies:
  - {name: cube, shape: box, size_m: [0.05, 0.05, 0.05], mass_kg: 0.01, p_m: [0.45, 0.0, 0.425],
     material: foam}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.20, -0.02, 0.55], rpy_deg: [90, 0, -90]}
