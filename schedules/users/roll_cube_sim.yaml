# Issue 18 item 3 first tried on a cube (the roll of schedules/users/roll_sim.yaml is now a lying
# marker's): a virtual user pinches a light 5 cm cube off a flat table (thumb and index, from
# above), lifts it 5 cm, holds it, rolls it between thumb and index by finger motion alone
# (`roll 90 deg`: models/users/roll.h, docs/users.md Roll) and holds it 1 s, in the physical
# mode. Kept for what it teaches: the pinch of a box placed for the roll (models/users/pinch.h:
# the pads across two side faces at their centres) lifts and holds the cube
# (tests/models/users/roll_place_test.cpp), and a cube does not roll between two fingertips: a
# distal phalanx lies flat on a face and the squeeze turns it back, and it must pass over its
# edges (√2 w across at 45°) to turn 90° (docs/experiments.md, "Dextrous roll (issue 18 item
# 3)": 0 of users 10001-10100). What differs from users/cube_table_sim.yaml (whose hand,
# devices and classifier this is):
#   no grasp.coupling: nothing pulls the cube; the simulated fingers (physics.ode hand_mode
#     simulated) hold it by the friction of their contacts alone (classifier hold: friction,
#     soft fingertips torsional_friction_m 0.003 m, docs/grasp.md)
#   the scene: scenes/roll_cube.yaml, a 10 g foam cube (mu 1.0); skin's spin_resistance_m 0.003
#     gives the physics the same torsional friction as the classifier assumes
# A sweep of it: schedules/sweeps/users_roll.yaml with `schedule: ../users/roll_cube_sim.yaml`.
tactus: 1
run: {duration: 8 s, seed: 1}
instances:
  - name: user
    impl: user.task
    rate: 600 Hz
    params:
      scene: scenes/roll_cube.yaml
      tasks:
        - grasp cube pinch above
        - lift 5 cm
        - wait 0.5 s
        - roll 90 deg
        - wait 1 s
  - name: glove
    impl: glove.sim
    rate: 100 Hz
    variants:
      glove.sim: {noise_counts: 0.5}
      glove.hw.cyberglove: {port: emulator}
      glove.replay: {file: recordings/glove.journal}
  - name: tracker
    impl: tracker.sim
    rate: 120 Hz
    variants:
      tracker.sim: {noise_m: 8e-4, noise_rad: 0.0026}
      tracker.hw.fastrak: {port: emulator}
      tracker.replay: {file: recordings/tracker.journal}
  - name: hand
    impl: hand.kinematics
    rate: 200 Hz
    params: {sensors: 18, length_m: 0.19, breadth_m: 0.085, hand: right}
  - name: world
    impl: physics.ode
    params: {scene: scenes/roll_cube.yaml, hand_mode: simulated}
  # release_steps 20 (100 ms), as in schedules/paper/bunny.yaml: at the tracker's specification
  # noise the single contacts of a held object flicker; a held grasp survives that.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/roll_cube.yaml, release_steps: 20, release_rule: contact,
             hold: friction, torsional_friction_m: 0.003,
             patch_radius_m: 0.005, min_regions: 2}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
    params: {source: stretch}
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: scenes/roll_cube.yaml, hand_skin: ../../models/assets/hand,
             camera_eye_m: [0.6, -0.35, 0.6], camera_target_m: [0.45, 0.0, 0.47],
             camera_fov_deg: 35}
  - name: touch
    impl: haptic.sim
    rate: 500 Hz
    variants:
      haptic.hw.cybertouch: {port: emulator}
      haptic.replay: {file: recordings/touch.journal}
connections:
  - user.hand_rad -> glove.hand_rad
  - user.wrist -> tracker.pose1
  - glove.angles_rad -> hand.angles_rad
  - glove.sample_time_ns -> hand.glove_time_ns
  - tracker.station1 -> hand.tracker
  - hand.proxies -> world.hand_proxies
  - world.contacts -> grasp.contacts
  - hand.joints_rad -> grasp.joints_rad
  - world.cube -> grasp.cube_state
  - grasp.collisions_off -> world.collisions_off
  - world.contacts -> haptics.contacts
  - world.hand_stretch_m -> haptics.stretch_m
  - world.hand_proxies -> camera.hand_proxies
  - world.hand_links -> camera.hand_links
  - hand.proxies -> camera.hand_ghost_proxies
  - hand.links -> camera.hand_ghost_links
  - haptics.amplitude -> touch.amplitude
  - haptics.amplitude -> user.amplitude
  - world.cube -> user.cube_state
  - grasp.cube -> user.cube_grasp
# The cube rests at 0.425 m (the table's top 0.40 plus half its 5 cm) with the identity
# orientation, so its quaternion's w = cos(turn / 2): |w| <= 0.7071 is a turn of at least 90
# deg from where it lay, about any axis (the user's `roll` event measures the turn about the roll
# axis a, and succeeds from half the angle asked). When each task happens depends on the user,
# so only the end is a fixed window: the user's last task (wait 1 s) ends before it if it
# succeeds.
expect:
  # The user's own outcome (docs/users.md, Events and outcomes): at most one of these fails, and
  # as the first failed expectation its name is the row's reason in a sweep's results table.
  - {name: no_contact, event: no_contact, source: user, happened: false}
  - {name: pushed_away, event: pushed_away, source: user, happened: false}
  - {name: slipped, event: slipped, source: user, happened: false}
  - {name: dropped, event: dropped, source: user, happened: false}
  - {name: timed_out, event: timed_out, source: user, happened: false}
  - {name: out_of_reach, event: out_of_reach, source: user, happened: false}
  - {name: the user did every task, event: done, source: user, count: 1}
  - {name: the classifier grasped the cube once, event: grasp, source: grasp, count: 1}
  - {name: the classifier never let go, event: release, source: grasp, happened: false}
  - {name: the cube is turned by at least 90 deg at the end, port: world.cube, field: "q[0]", during: [7.9 s, 7.99 s], min: -0.7071, max: 0.7071}
  - {name: the cube is still up in the hand at the end, port: world.cube, field: "p_m[2]", during: [7.9 s, 7.99 s], min: 0.445}
