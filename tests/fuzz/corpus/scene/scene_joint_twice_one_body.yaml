bodies: [{name: a, shape: sphere, radius_m: 0.1}, {name: b, shape: sphere, radius_m: 0.1}]
joints: [{name: j, type: fixed, bodies: [a, a]}]
