# Bad: unknown top-level key 'connection' (the key is 'connections').
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
connection:
  - src.y -> src.scale
