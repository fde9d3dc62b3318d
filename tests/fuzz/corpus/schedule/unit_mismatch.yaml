# Bad: a V output feeds an input in A.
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
    params: {unit: A}
connections:
  - src.y -> lp.u
