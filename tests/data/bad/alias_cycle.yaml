# Bad: an alias inside its own anchor: the value contains itself without end.
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: signal.sine, rate: 10 Hz}
timeline:
  - {at: 0 s, set: src.scale, value: &v [1, *v]}
