# A virtual user picks a rubber ball off a flat table, lifts it 10 cm and throws it at a target
# on the ground 1.5 m away at 4 m/s (issue 17): the hand draws back, strokes toward the target
# at the launch angle that reaches it and cruises at the speed, and opens so that the classifier
# lets go in the cruise (docs/users.md, "Throw").
#
# Whether the task succeeds depends on the user (user number `seed` of the default population,
# docs/users.md): the expectations say so (exit 0 or 1) and the user's events give the reason.
# Devices at their specification noise; the same file runs with the emulators or replayed, as
# schedules/users/cube_table.yaml says.
tactus: 1
run: {duration: 10 s, seed: 1}
instances:
  - name: user
    impl: user.task
    rate: 600 Hz
    params:
      scene: scenes/throw.yaml
      tasks:
        - grasp ball power above
        - lift 10 cm
        - throw at target 4 m/s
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
    params: {scene: scenes/throw.yaml}
  # release_steps 20 (100 ms), as in schedules/paper/bunny.yaml: at the tracker's specification
  # noise the single contacts of a held object flicker; a held grasp survives that.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/throw.yaml, release_steps: 20}
  # velocity_window 100 ms: the release velocity is the hand's over the stroke's cruise, where
  # the window does not lag (docs/users.md, "Throw"), not one tracker sample's (at 4 m/s those
  # read 1.5-6.3 m/s when the user's poses came at 100 Hz and the tracker sampled at 60 Hz).
  - name: couple_ball
    impl: grasp.coupling
    params: {scene: scenes/throw.yaml, object: ball, velocity_window: 100 ms}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: scenes/throw.yaml, hand_skin: ../../models/assets/hand,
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
  - world.ball -> grasp.ball_state
  - grasp.collisions_off -> world.collisions_off
  - grasp.ball -> couple_ball.grasp
  - world.ball -> couple_ball.object
  - hand.palm_frame -> couple_ball.palm
  - hand.wrist -> couple_ball.wrist
  - hand.v_m_s -> couple_ball.v_m_s
  - hand.w_rad_s -> couple_ball.w_rad_s
  - couple_ball.wrench -> world.ball_wrench
  - world.contacts -> haptics.contacts
  - haptics.amplitude -> touch.amplitude
  - haptics.amplitude -> user.amplitude
  - world.ball -> user.ball_state
  - grasp.ball -> user.ball_grasp
# Thrown: the ball leaves the table (below its top, 0.40 m, at the end: it flew off).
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
  - {name: missed, event: missed, source: user, happened: false}
  - {name: the user did every task, event: done, source: user, count: 1}
  - {name: the classifier grasped the ball, event: grasp, source: grasp, min_count: 1}
  - {name: the ball is off the table at the end, port: world.ball, field: "p_m[2]", during: [9.9 s, 9.99 s], max: 0.38}
