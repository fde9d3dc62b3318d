# Bad: rate unit 'Hertz' (write 'Hz' or 'kHz').
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 90 Hertz
