# Bad: run.seed is negative.
tactus: 1
run:
  duration: 1 s
  seed: -1
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
