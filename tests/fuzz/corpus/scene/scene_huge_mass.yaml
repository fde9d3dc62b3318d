bodies: [{name: a, shape: sphere, radius_m: 0.1, mass_kg: 1e300}]
static: [{name: g, shape: plane, normal: [0, 0, 1]}]
