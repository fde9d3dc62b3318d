# The paper's spring-damper experiment (section 4.2, figure 4): a green box acting as a tray,
# with a red box resting on it, on a table within reach of a right hand.
# schedules/paper/tray.yaml and tray_sharp.yaml grasp the tray at its corner and carry it.
# Keys: docs/scenes.md.
#
# The tray is a 0.115 x 0.275 x 0.05 m box whose +x/+y corner is the cube of
# schedules/scenes/grasp.yaml (faces at x = 0.475 m, y = -0.125 m, z = 0.40 and 0.45 m), so
# the closing posture fitted there grips it: palm on the top, index down the +y face, middle
# under the bottom, ring on the +x face. The table stops 3.5 cm short of the tray's +x edge,
# leaving room for the middle finger under it.
#
# The closing fingers push the tray toward -x and -y; on the bare table it would slide away
# from them, so the tray stands in a corner of a low rim. The rim is frictionless against the
# tray (the pair's mu 0), so it takes those pushes and drags nothing when the tray is lifted.
#
# The red box rests on the tray's centre, above its centre of mass; box and tray are lacquered
# (mu 0.3 between them: the box slides once the tray accelerates faster than 0.3 g = 2.9 m/s^2).
materials:
  - {name: skin, mu: 1.0}
  - {name: wood, mu: 0.5}
  - {name: lacquer, mu: 0.3}
  - {name: smooth, mu: 0}
pairs:
  - {materials: [smooth, lacquer], mu: 0}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: table, shape: box, size_m: [0.16, 0.34, 0.40], p_m: [0.36, -0.27, 0.20], material: wood}
  - {name: rim_back, shape: box, size_m: [0.01, 0.34, 0.015], p_m: [0.355, -0.27, 0.4075], material: smooth}
  - {name: rim_side, shape: box, size_m: [0.17, 0.01, 0.015], p_m: [0.36, -0.405, 0.4075], material: smooth}
bodies:
  - {name: tray, shape: box, size_m: [0.115, 0.275, 0.05], density_kg_m3: 150, p_m: [0.4175, -0.2625, 0.425],
     material: lacquer}
  - {name: box, shape: box, size_m: [0.05, 0.05, 0.05], density_kg_m3: 400, p_m: [0.4175, -0.2625, 0.475],
     material: lacquer}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.3903, -0.1394, 0.60], rpy_deg: [90, 0, -90]}
