# Bad: an event expectation with both count and min_count, which contradict each other.
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: signal.sine, rate: 10 Hz}
expect:
  - {event: grasp, count: 1, min_count: 2}
