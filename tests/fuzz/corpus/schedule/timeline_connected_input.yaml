# Bad: the timeline sets mix.a, which a connection already drives.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
  - name: mix
    impl: math.sum
    rate: 100 Hz
connections:
  - src.y -> mix.a
timeline:
  - at: 0.5 s
    set: mix.a
    value: 1
