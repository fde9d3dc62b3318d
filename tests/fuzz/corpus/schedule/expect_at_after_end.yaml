# Bad: an 'at' expectation at the end of the run (the run covers [0, 1 s)).
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
expect:
  - name: final value
    port: src.y
    at: 1 s
    value: 0
    tol: 0.01
