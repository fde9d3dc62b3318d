# Bad: params given as a list instead of a map of name: value.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
    params: [1.0, 2]
