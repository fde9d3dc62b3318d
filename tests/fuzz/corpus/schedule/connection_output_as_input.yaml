# Bad: the connection's target lp.y is an output, not an input.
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
  - src.y -> lp.y
