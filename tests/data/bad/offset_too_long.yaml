# Bad: an offset beyond 10^9 s: offset + duration + period would wrap int64 nanoseconds.
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: signal.sine, rate: 10 Hz, offset: 9000000000 s}
