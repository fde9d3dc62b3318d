# Bad: two instances named 'src'.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
  - name: src
    impl: signal.noise
    rate: 100 Hz
