# Bad: a rate whose period (10^10 s) is longer than any duration a schedule can hold.
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: signal.sine, rate: 1/10000000000 Hz}
