# The Stanford bunny (Stanford Computer Graphics Laboratory; models/assets/bunny/ATTRIBUTION.md)
# on a plinth, within reach of a right hand: schedules/paper/bunny.yaml grasps it, lifts it,
# holds it and puts it back. Keys: docs/scenes.md.
#
# The mesh at its own size, 15.5 cm long and 15 cm tall to the ear tips; rpy (90, 0, 0) stands
# it up (the file's y is up), facing -x. Its flat base (the file's y = 0.0334 m) rests on the
# plinth's top at z = 0.40 m: p_m[2] = 0.40 - 0.0334. 0.2 kg: a light, hollow figurine.
#
# The skin-clay pair is soft, as a finger pad is: ODE's contact stiffness is ERP / (h CFM) =
# 0.2 / (0.005 * 1e-2) = 4000 N/m (about 4 N per mm of press), where the default CFM 1e-5
# would make it 4e6 N/m. With that rigid a contact the simulated tracker's noise (0.8 mm per
# sample) knocks the bunny about its plinth before the fingers have closed. The plinth is
# topped with rubber.
materials:
  - {name: skin, mu: 1.0}
  - {name: clay, mu: 0.6}
  - {name: rubber, mu: 1.2}
  - {name: wood, mu: 0.5}
pairs:
  - {materials: [skin, clay], soft_cfm: 1e-2}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: wood}
  - {name: plinth, shape: box, size_m: [0.07, 0.05, 0.4], p_m: [0.415, 0.0, 0.2], material: rubber}
bodies:
  - {name: bunny, shape: mesh, mesh: cube.ply,
     mass_kg: 0.2, p_m: [0.435, 0.01, 0.3666], rpy_deg: [90, 0, 0], material: clay}
hands:
  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, material: skin,
     p_m: [0.483, 0.062, 0.567], rpy_deg: [90, 0, 180]}
