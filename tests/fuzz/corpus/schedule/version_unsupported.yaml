# Bad: schedule format version 2 (this build reads version 1).
tactus: 2
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
