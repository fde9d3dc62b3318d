bodies: [{name: a, shape: mesh, mesh: cube.obj, mesh_scale: 1e200}]
