# Bad: an implementation name with a NUL in it ("\0"): the message shows it escaped, whole.
tactus: 1
run: {duration: 1 s}
instances:
  - {name: src, impl: "signal.si\0ne", rate: 10 Hz}
