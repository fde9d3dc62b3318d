materials:
  - {name: m, mu: -1, max_contacts: 65}
bodies:
  - {name: a, shape: box, size_m: [1, 0, 1], material: nothing}
