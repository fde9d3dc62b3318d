# Bad: lp.u has no source and filter.lowpass gives it no default.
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
