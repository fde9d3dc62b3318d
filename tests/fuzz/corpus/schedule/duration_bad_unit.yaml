# Bad: run.duration has an unknown unit.
tactus: 1
run:
  duration: 10 parsecs
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
