# Bad: a variant's parameters must be a map, not a list.
tactus: 1
run:
  duration: 1 s
instances:
  - name: glove
    impl: glove.sim
    rate: 100 Hz
    variants:
      glove.hw.cyberglove: [port, emulator]
