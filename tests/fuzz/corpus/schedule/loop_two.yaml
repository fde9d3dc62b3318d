# Bad: algebraic loop between two gains connected directly both ways.
tactus: 1
run:
  duration: 1 s
instances:
  - name: fwd
    impl: math.gain
    rate: 100 Hz
  - name: back
    impl: math.gain
    rate: 100 Hz
    params: {k: 0.5}
connections:
  - fwd.y -> back.u
  - back.y -> fwd.u
