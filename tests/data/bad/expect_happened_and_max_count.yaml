# Bad: an event expectation with happened and max_count, which contradict each other.
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: signal.sine, rate: 10 Hz}
expect:
  - {event: grasp, happened: false, max_count: 3}
