# Bad: signal.sine has no output 'out' (it is 'y').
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
  - src.out -> lp.u
