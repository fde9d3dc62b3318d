# Bad: algebraic loop mix -> smooth -> damp -> mix, all direct (demo.yaml delays damp.y).
tactus: 1
run:
  duration: 1 s
instances:
  - name: source
    impl: signal.sine
    rate: 1000 Hz
  - name: mix
    impl: math.sum
    rate: 1000 Hz
    params: {gains: [1, 0, -1]}
  - name: smooth
    impl: filter.lowpass
    rate: 1000 Hz
  - name: damp
    impl: math.gain
    rate: 1000 Hz
    params: {k: 0.25}
connections:
  - source.y -> mix.a
  - mix.y -> smooth.u
  - smooth.y -> damp.u
  - damp.y -> mix.c
