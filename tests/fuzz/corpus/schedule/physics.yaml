# The contact solver on its own: a sphere and the Stanford bunny dropped on the ground, a second one thrown at a wall
# of 55 boxes, which takes the hit. Run with `./tactus run schedules/physics.yaml --trace out/physics.trace`, then
# `./tactus trace export out/physics.trace --csv --ports world.ball,world.b9_2`.
tactus: 1
run:
  duration: 4 s
  seed: 1
instances:
  - name: world
    impl: physics.ode
    params: {scene: scenes/drop_wall.yaml}
trace:
  ports: [world.drop, world.bunny, world.ball, world.b9_2, world.b5_2, world.diagnostics]
expect:
  - name: the dropped sphere comes to rest on the ground
    port: world.drop
    field: "p_m[2]"
    during: [3 s, 3.99 s]
    min: 0.095
    max: 0.105
  - name: the bunny lands on its side and rests on the ground (no tunnelling)
    port: world.bunny
    field: "p_m[2]"
    during: [1 s, 3.99 s]
    min: 0.05
    max: 0.058
  - name: the thrown sphere bounces back off the wall
    port: world.ball
    field: "v_m_s[0]"
    during: [1 s, 3.99 s]
    max: 0
  - name: the wall takes the hit and stands
    port: world.b9_2
    field: "p_m[2]"
    during: [0 s, 3.99 s]
    min: 0.94
    max: 0.97
  - name: nothing explodes
    port: world.diagnostics
    field: max_speed_m_s
    during: [0 s, 3.99 s]
    max: 10
