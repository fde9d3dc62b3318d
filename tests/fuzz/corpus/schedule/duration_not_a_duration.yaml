# Bad: run.duration is a word, not a number with a unit.
tactus: 1
run:
  duration: ten
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
