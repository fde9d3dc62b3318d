# Bad: the timeline gives two numbers for src.scale, a single f64.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
timeline:
  - at: 0.5 s
    set: src.scale
    value: [1, 2]
