# Bad: an alias bomb: each timeline value names the one before ten times (10^8 numbers).
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: signal.sine, rate: 10 Hz}
timeline:
  - {at: 0 s, set: src.scale, value: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}
  - {at: 0 s, set: src.scale, value: &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]}
  - {at: 0 s, set: src.scale, value: &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]}
  - {at: 0 s, set: src.scale, value: &a3 [*a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2]}
  - {at: 0 s, set: src.scale, value: &a4 [*a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3]}
  - {at: 0 s, set: src.scale, value: &a5 [*a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4]}
  - {at: 0 s, set: src.scale, value: &a6 [*a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5]}
  - {at: 0 s, set: src.scale, value: &a7 [*a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6]}
