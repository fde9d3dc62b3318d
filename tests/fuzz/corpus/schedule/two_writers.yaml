# Bad: two connections write into lp.u.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
  - name: hiss
    impl: signal.noise
    rate: 100 Hz
  - name: lp
    impl: filter.lowpass
    rate: 100 Hz
connections:
  - src.y -> lp.u
  - hiss.y -> lp.u
