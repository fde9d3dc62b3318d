# Bad: a duration beyond 10^9 s (about 31 years), where sums of times could overflow.
tactus: 1
run: {duration: 9223372036 s}
instances:
  - {name: src, impl: signal.sine, rate: 10 Hz}
