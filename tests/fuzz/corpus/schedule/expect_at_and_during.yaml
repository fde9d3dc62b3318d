# Bad: an expectation with both 'at' and 'during'.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
expect:
  - port: src.y
    at: 0.5 s
    during: [0 s, 0.9 s]
    value: 0
    min: -1
    max: 1
