# Bad: run gives duration twice; YAML keeps one silently, tactus refuses the map.
tactus: 1
run:
  duration: 1 s
  duration: 2 s
instances: []
