# Bad: not valid YAML (the flow map of params is never closed).
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
    params: {amplitude: 1.0, frequency_Hz: 2
