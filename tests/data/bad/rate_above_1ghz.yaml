# Bad: a rate above 1 GHz: activations less than 1 ns apart.
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: signal.sine, rate: 2000000 kHz}
