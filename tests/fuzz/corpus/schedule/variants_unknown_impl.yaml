# Bad: a variant names an implementation that does not exist (glove.hw.cyberglov).
tactus: 1
run:
  duration: 1 s
instances:
  - name: glove
    impl: glove.sim
    rate: 100 Hz
    variants:
      glove.hw.cyberglov: {port: emulator}
