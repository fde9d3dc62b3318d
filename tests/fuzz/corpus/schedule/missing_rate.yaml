# Bad: the instance has no rate and signal.sine has no default rate.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    params: {frequency_Hz: 2}
