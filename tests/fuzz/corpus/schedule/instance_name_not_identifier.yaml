# Bad: instance name '2nd-filter' is not an identifier.
tactus: 1
run:
  duration: 1 s
instances:
  - name: 2nd-filter
    impl: signal.sine
    rate: 100 Hz
