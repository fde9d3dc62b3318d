# Bad: stats.count is an i64, math.gain's input u is an f64.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
  - name: stats
    impl: sink.stats
    rate: 100 Hz
  - name: amp
    impl: math.gain
    rate: 100 Hz
    params: {unit_in: ""}
connections:
  - src.y -> stats.u
  - stats.count -> amp.u
