# Bad: connection source 'mix' lacks '.port' (write mix.y).
tactus: 1
run:
  duration: 1 s
instances:
  - name: mix
    impl: math.sum
    rate: 100 Hz
  - name: lp
    impl: filter.lowpass
    rate: 100 Hz
connections:
  - mix -> lp.u
