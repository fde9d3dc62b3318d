# A plant driven from Python (python/tests/test_external.py): `ctrl` is external, its output
# `u` integrated by `plant`; a controller loop in Python reads plant.y and sets ctrl.u.
tactus: 1
run: {duration: 2 s}
instances:
  - name: ctrl
    impl: external
    rate: 100 Hz
    params:
      ports: {u: {type: f64, unit: V}, gains: "[f64]", target: devices.Pose}
  - name: plant
    impl: filter.integrator
    rate: 100 Hz
connections:
  - ctrl.u -> plant.u
