# Bad: parameter cutoff_Hz is a number, not the word 'fast'.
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
      cutoff_Hz: fast
connections:
  - src.y -> lp.u
