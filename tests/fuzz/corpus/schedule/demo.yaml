# The kernel demonstration: a multi-rate loop with a random component, a delayed feedback
# edge, a component without feedthrough, an observer, a timeline stimulus and expectations.
#
#   source (1 kHz) ─┐
#   noise (200 Hz) ─┼─► mix (1 kHz) ─► smooth (1 kHz) ─► stats (90 Hz) ─ crossing events
#        feedback ──┘        ▲              │ └──────► area (120 Hz, no feedthrough)
#         (delayed)          └── damp ◄─────┘ └──────► show (observer, 2 Hz)
#
# Run it with `./tactus run schedules/demo.yaml`; every key is explained in docs/schedules.md.
tactus: 1
run:
  duration: 10 s
  seed: 7
instances:
  - name: source
    impl: signal.sine
    rate: 1000 Hz
    params: {amplitude: 1.0, frequency_Hz: 0.5, unit: V}
  - name: noise
    impl: signal.noise
    rate: 200 Hz
    params: {sigma: 0.05, unit: V}
  - name: mix
    impl: math.sum
    rate: 1000 Hz
    params: {gains: [1, 1, -1], unit: V}
  - name: smooth
    impl: filter.lowpass
    rate: 1000 Hz
    params: {cutoff_Hz: 2, unit: V}
  - name: damp
    impl: math.gain
    rate: 1000 Hz
    params: {k: 0.25}
  - name: stats
    impl: sink.stats
    rate: 90 Hz
    params: {level: 0.5}
  - name: area
    impl: filter.integrator
    rate: 120 Hz
    params: {unit_in: V, unit_out: V s}
  - name: show
    impl: observe.print
    rate: 2 Hz
    offset: 250 ms
    params: {label: smooth.y}
connections:
  - source.y -> mix.a
  - noise.y -> mix.b
  - mix.y -> smooth.u
  - smooth.y -> damp.u
  - from: damp.y
    to: mix.c
    delayed: true
  - smooth.y -> stats.u
  - smooth.y -> area.u
  - smooth.y -> show.u
timeline:
  - at: 6 s
    set: source.scale
    value: 2
# The loop's steady-state gain at 0.5 Hz is |1 / (1 + 0.25 + j 0.5/2)| = 0.7845 (low-pass
# H = 1 / (1 + j f/fc) with feedback 0.25 H), so the swing is ±0.78 V, then ±1.57 V from 6 s.
expect:
  - name: the loop stays bounded before the stimulus
    port: smooth.y
    during: [0 s, 5.9 s]
    min: -0.82
    max: 0.82
  - name: the stimulus doubles the swing
    port: stats.max
    at: 9.9 s
    value: 1.569
    tol: 0.03
  - name: the filtered signal rises through 0.5 V once per period
    event: crossing
    source: stats
    count: 5
  - name: stats saw every 90 Hz activation
    port: stats.count
    at: 9.999 s
    value: 900
