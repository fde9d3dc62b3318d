# Bad: unknown key 'rat' inside an instance (the key is 'rate').
tactus: 1
run:
  duration: 1 s
instances:
  - name: src
    impl: signal.sine
    rat: 100 Hz
