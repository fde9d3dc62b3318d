# Bad: the expectation names a field 'x' of lp.y, a plain f64 with no fields.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
  - name: lp
    impl: filter.lowpass
    rate: 100 Hz
connections:
  - src.y -> lp.u
expect:
  - port: lp.y
    field: x
    at: 0.5 s
    value: 0
