# Bad: 'delayed' must be true or false, not 'yes'.
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
  - name: lp
    impl: filter.lowpass
    rate: 100 Hz
connections:
  - from: src.y
    to: lp.u
    delayed: yes
