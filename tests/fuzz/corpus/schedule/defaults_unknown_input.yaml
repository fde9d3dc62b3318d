# Bad: defaults names 'scael', which is not an input of signal.sine (it is 'scale').
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rate: 100 Hz
    defaults: {scael: 2}
