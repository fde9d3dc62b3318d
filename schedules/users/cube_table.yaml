# A virtual user picks a 5 cm cube off a flat table, lifts it 15 cm, holds it and puts it back
# (issue 17). The user (user.task, models/users/task_user.h) is user number `seed` of the
# default population (docs/users.md): it reaches with a Fitts'-law duration, opens its hand to
# an aperture that scales with the cube's width, closes each digit until that digit's
# actuator buzzes (haptics.amplitude, the CyberTouch's command), squeezes on and holds. Nothing
# below is a coordinate: the tasks name the scene's bodies.
#
# Whether the task succeeds depends on the user: the expectations say so (exit 0 or 1), and the
# user's own events (reach, close, contact, lift, place, release, and its failure reason) are
# in the summary. The devices run at their specification noise (docs/users.md, Device noise).
# The same file runs with the real adapters against emulators, or replayed (docs/devices.md):
#   ./tactus run schedules/users/cube_table.yaml --seed 7 --impl glove=glove.hw.cyberglove \
#       --impl tracker=tracker.hw.fastrak --impl touch=haptic.hw.cybertouch
tactus: 1
run: {duration: 10 s, seed: 1}
instances:
  - name: user
    impl: user.task
    rate: 600 Hz
    params:
      scene: scenes/cube_table.yaml
      tasks:
        - grasp cube power above
        - lift 15 cm
        - wait 1 s
        - place on table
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
    params: {scene: scenes/cube_table.yaml}
  # release_steps 20 (100 ms), as in schedules/paper/bunny.yaml: at the tracker's specification
  # noise the single contacts of a held object flicker; a held grasp survives that.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/cube_table.yaml, release_steps: 20}
  - name: couple
    impl: grasp.coupling
    params: {scene: scenes/cube_table.yaml, object: cube}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: scenes/cube_table.yaml, hand_skin: ../../models/assets/hand,
             camera_eye_m: [1.0, -0.75, 0.8], camera_target_m: [0.4, 0.0, 0.45],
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
  - grasp.cube -> couple.grasp
  - world.cube -> couple.object
  - hand.palm_frame -> couple.palm
  - hand.wrist -> couple.wrist
  - hand.v_m_s -> couple.v_m_s
  - hand.w_rad_s -> couple.w_rad_s
  - couple.wrench -> world.cube_wrench
  - world.contacts -> haptics.contacts
  - haptics.amplitude -> touch.amplitude
  - haptics.amplitude -> user.amplitude
  - world.cube -> user.cube_state
  - grasp.cube -> user.cube_grasp
# The cube rests at 0.425 m (the table's top 0.40 plus half its 5 cm). The user's events say
# whether each task succeeded (its own checks: lifted by at least half the 15 cm, put down
# within 1 cm of resting on the table); the classifier's events and the cube's height at the
# end check it independently. When each task happens depends on the user, so no window is
# fixed before the end.
expect:
  # The user's own outcome (docs/users.md, Events and outcomes): at most one of these fails, and
  # as the first failed expectation its name is the row's reason in a sweep's results table.
  - {name: no_contact, event: no_contact, source: user, happened: false}
  - {name: pushed_away, event: pushed_away, source: user, happened: false}
  - {name: slipped, event: slipped, source: user, happened: false}
  - {name: dropped, event: dropped, source: user, happened: false}
  - {name: released_early, event: released_early, source: user, happened: false}
  - {name: timed_out, event: timed_out, source: user, happened: false}
  - {name: out_of_reach, event: out_of_reach, source: user, happened: false}
  - {name: the user did every task, event: done, source: user, count: 1}
  - {name: the classifier grasped the cube, event: grasp, source: grasp, min_count: 1}
  - {name: the cube is back on the table at the end, port: world.cube, field: "p_m[2]", during: [9.9 s, 9.99 s], min: 0.415, max: 0.435}
