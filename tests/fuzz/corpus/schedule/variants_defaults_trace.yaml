tactus: 1
run: {duration: 2 s, seed: 3, pacing: fast}
instances:
  - name: src
    impl: signal.sine
    rate: 500/3 Hz
    offset: 1 ms
    params: {amplitude: 2}
    variants:
      signal.sine: {frequency_Hz: 4}
      replay: {file: src.journal}
  - name: sum
    impl: math.sum
    rate: 1 kHz
    defaults: {b: 0.5, c: [1]}
  - name: stats
    impl: sink.stats
    rate: 1 kHz
    journal: stats.journal
connections:
  - {from: src.y, to: sum.a}
  - sum.y -> stats.u
timeline:
  - {at: 500 ms, set: src.scale, value: 3}
  - {at: 1 s, set: src.scale, value: true}
trace:
  file: out.trace
  ports: [sum.y, stats.max]
expect:
  - {port: stats.max, during: [1 s, 1.5 s], min: 0}
  - {event: crossing, source: stats, min_count: 0, max_count: 9}
  - {event: never, happened: false}
