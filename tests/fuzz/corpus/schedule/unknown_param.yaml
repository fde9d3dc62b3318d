# Bad: filter.lowpass has no parameter 'cutoff' (it is 'cutoff_Hz').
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
    params: {cutoff: 3}
connections:
  - src.y -> lp.u
