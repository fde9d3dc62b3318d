# Bad: the chosen implementation's variant gives a parameter it does not have (noise is glove.sim's noise_counts).
tactus: 1
run:
  duration: 1 s
instances:
  - name: glove
    impl: glove.sim
    rate: 100 Hz
    variants:
      glove.sim: {noise: 0.5}
      glove.hw.cyberglove: {port: emulator}
