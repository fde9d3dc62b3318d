# Bad: physics.ode advances by its `step` per activation, so its rate is 1/step; 100 Hz is not.
tactus: 1
run:
  duration: 1 s
instances:
  - name: world
    impl: physics.ode
    rate: 100 Hz
    params: {scene: ../../../schedules/scenes/hand_touch.yaml, step: 5 ms}
