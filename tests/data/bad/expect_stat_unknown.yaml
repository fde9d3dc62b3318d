# Bad: a 'during' expectation with a statistic the checker does not know.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
expect:
  - {name: mostly up, port: src.y, during: [0 s, 0.9 s], min: 0, stat: median}
