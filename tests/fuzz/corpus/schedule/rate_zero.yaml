# Bad: a rate of 0 Hz.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 0 Hz
