# Bad: run has no duration.
tactus: 1
run:
  seed: 3
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
