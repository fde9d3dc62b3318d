# Bad: 'stat' summarises a window, so it cannot go with 'at'.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
expect:
  - {port: src.y, at: 0.5 s, value: 0, stat: mean}
