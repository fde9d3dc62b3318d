# Bad: the component rejects a negative cut-off frequency.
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
    params:
      cutoff_Hz: -1
connections:
  - src.y -> lp.u
