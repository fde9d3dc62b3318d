# A light marker lying on a flat table across the reach (its axis along y), and a right hand
# resting above the table's near edge: schedules/users/roll_sim.yaml pinches it across its axis,
# lifts it and rolls it between thumb and index about its own axis (issue 18 item 3). Keys:
# docs/scenes.md. The table and the hand are cube_table.yaml's; nothing is fitted to a grasp.
# The marker is a spool: a 15 mm capsule (6 g of foam, mu 1.0 as the cube's of
# scenes/roll_cube.yaml) welded between two 40 mm balls at its ends (2 g each), which it lies on,
# so that its axis is 20 mm above the table and the pads, at the axis's height, meet it with the
# fingertips clear of the table. Why this shape (docs/experiments.md "Dextrous roll"): a plain
# lying marker 20-25 mm across puts the pads 10-12 mm above the table, the thumb lands on the
# table and most pinches lost it in the lift; one 30 mm across does not turn 90°, as the contact
# must roll along the index's distal pad by s_i and that pad is about 20 mm long, so θ·d has to
# stay near 35 mm (the thumb gives about 10). A capsule, not a cylinder: ODE collides a cylinder
# with the hand's capsules only through libccd, whose single contact's normal was 10-25° off the
# surface's in the roll; capsule against capsule is ODE's own. Foam's rolling resistance of 1 mm
# is an assumption for a soft body. Skin's spin_resistance_m 0.003 is a fingertip's torsional
# friction, as in roll_cube.yaml (tests/models/users/roll_pinch_test.cpp).
materials:
  - {name: skin, mu: 1.0, spin_resistance_m: 0.003}
  - {name: wood, mu: 0.5}
  - {name: foam, mu: 1.0, rolling_resistance_m: 0.001}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: table, shape: box, size_m: [0.8, 1.0, 0.04], p_m: [0.45, 0.0, 0.38], material: wood}
bodies:
  - {name: marker, shape: capsule, radius_m: 0.0075, length_m: 0.07, mass_kg: 0.006,
     p_m: [0.45, 0.0, 0.42], rpy_deg: [-90, 0, 0], material: foam}
  - {name: end_a, shape: sphere, radius_m: 0.02, mass_kg: 0.002, p_m: [0.45, 0.045, 0.42], material: foam}
  - {name: end_b, shape: sphere, radius_m: 0.02, mass_kg: 0.002, p_m: [0.45, -0.045, 0.42], material: foam}
joints:
  - {name: weld_a, type: fixed, bodies: [marker, end_a]}
  - {name: weld_b, type: fixed, bodies: [marker, end_b]}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.20, -0.02, 0.55], rpy_deg: [90, 0, -90]}
