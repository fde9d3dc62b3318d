# Bad: unknown implementation 'filter.lowpas' (a typo of filter.lowpass).
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
  - name: lp
    impl: filter.lowpas
    rate: 100 Hz
connections:
  - src.y -> lp.u
