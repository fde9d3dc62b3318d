# Bad: run.pacing is neither 'fast' nor 'realtime'.
tactus: 1
run:
  duration: 1 s
  pacing: slow
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
