# Bad: a timeline entry at 2 s in a run of 1 s.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
timeline:
  - at: 2 s
    set: src.scale
    value: 2
