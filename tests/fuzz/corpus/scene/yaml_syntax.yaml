bodies: [{name: a, shape: sphere, radius_m: 0.1}
