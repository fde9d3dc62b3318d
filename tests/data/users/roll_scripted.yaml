# A deterministic user rolling the lying marker of schedules/users/roll_sim.yaml (the same hand,
# devices, classifier and scene) in the physical mode: every spread of the default population
# set to 0 (the mean user: no reach or wrist error, a 1 µm tremor, the mean man's hand) and the
# devices without noise, so the run is the roll's physics, not a population draw
# (tests/models/users/roll_round_test.cpp pins what it does). Measured while writing it: the
# pinch lifts the marker and holds it, the roll turns it by 70° about its own axis and the
# hand holds it through the 1 s after: the 90° asked is not reached (docs/users.md "Roll").
tactus: 1
run: {duration: 8 s, seed: 1}
instances:
  - name: user
    impl: user.task
    rate: 600 Hz
    params:
      scene: ../../../schedules/users/scenes/roll.yaml
      population_params: {reach_error_sd_m: 0, wrist_error_sd_rad: 0, time_scale_log_sd: 0,
                          close_speed_sd_rad_s: 0, grip_sd_rad: 0, feel_threshold_sd: 0,
                          tremor_amp_median_m: 1e-6, tremor_amp_log_sd: 0,
                          hand_length_male_sd_m: 0, hand_length_female_sd_m: 0,
                          hand_breadth_male_sd_m: 0, hand_breadth_female_sd_m: 0,
                          reaction_sd_s: 0, female_fraction: 0, left_handed_fraction: 0}
      tasks:
        - grasp marker pinch above
        - lift 5 cm
        - wait 0.5 s
        - roll 90 deg
        - wait 1 s
  - name: glove
    impl: glove.sim
    rate: 100 Hz
    variants:
      glove.sim: {noise_counts: 0}
      glove.hw.cyberglove: {port: emulator}
      glove.replay: {file: recordings/glove.journal}
  - name: tracker
    impl: tracker.sim
    rate: 120 Hz
    variants:
      tracker.sim: {noise_m: 0, noise_rad: 0}
      tracker.hw.fastrak: {port: emulator}
      tracker.replay: {file: recordings/tracker.journal}
  - name: hand
    impl: hand.kinematics
    rate: 200 Hz
    params: {sensors: 18, length_m: 0.19, breadth_m: 0.085, hand: right}
  - name: world
    impl: physics.ode
    params: {scene: ../../../schedules/users/scenes/roll.yaml, hand_mode: simulated}
  # release_steps 20 (100 ms), as in schedules/paper/bunny.yaml: at the tracker's specification
  # noise the single contacts of a held object flicker; a held grasp survives that.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: ../../../schedules/users/scenes/roll.yaml, release_steps: 20, release_rule: contact,
             hold: friction, torsional_friction_m: 0.003,
             patch_radius_m: 0.005, min_regions: 2}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
    params: {source: stretch}
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: ../../../schedules/users/scenes/roll.yaml, hand_skin: ../../../models/assets/hand,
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
  - world.marker -> grasp.marker_state
  - world.end_a -> grasp.end_a_state
  - world.end_b -> grasp.end_b_state
  - grasp.collisions_off -> world.collisions_off
  - world.contacts -> haptics.contacts
  - world.hand_stretch_m -> haptics.stretch_m
  - world.hand_proxies -> camera.hand_proxies
  - world.hand_links -> camera.hand_links
  - hand.proxies -> camera.hand_ghost_proxies
  - hand.links -> camera.hand_ghost_links
  - haptics.amplitude -> touch.amplitude
  - haptics.amplitude -> user.amplitude
  - world.marker -> user.marker_state
  - grasp.marker -> user.marker_grasp
  - world.hand_proxies -> user.hand_seen
# Turned by at least 90°: the user's `roll` event, its twist about the marker's own axis since
# the roll began (docs/users.md Roll), is success only when it reaches the 90° asked, slipped
# otherwise. Not the orientation from where the marker lay: the pinch itself turns it by up to
# 30° about its axis as the first pad touches it. Still held at the end: the classifier never
# let go and the marker is up (its axis lies at 0.42 m on the table, 0.47 m lifted). When each
# task happens depends on the user, so only the end is a fixed window: the user's last task
# (wait 1 s) ends before it if it succeeds.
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
  - {name: the classifier grasped the marker once, event: grasp, source: grasp, count: 1}
  - {name: the classifier never let go, event: release, source: grasp, happened: false}
  - {name: the marker is still up in the hand at the end, port: world.marker, field: "p_m[2]", during: [7.9 s, 7.99 s], min: 0.44}
# The marker's orientation still in the hand before the roll (the roll begins at 3.37 s; the
# test checks it begins after this window) and at the end: the test takes the turn between
# them about the marker's axis.
measure:
  - {name: q0_before, port: world.marker, field: "q[0]", stat: final, during: [3.3 s, 3.35 s]}
  - {name: q1_before, port: world.marker, field: "q[1]", stat: final, during: [3.3 s, 3.35 s]}
  - {name: q2_before, port: world.marker, field: "q[2]", stat: final, during: [3.3 s, 3.35 s]}
  - {name: q3_before, port: world.marker, field: "q[3]", stat: final, during: [3.3 s, 3.35 s]}
  - {name: q0_end, port: world.marker, field: "q[0]", stat: final, during: [7.9 s, 7.99 s]}
  - {name: q1_end, port: world.marker, field: "q[1]", stat: final, during: [7.9 s, 7.99 s]}
  - {name: q2_end, port: world.marker, field: "q[2]", stat: final, during: [7.9 s, 7.99 s]}
  - {name: q3_end, port: world.marker, field: "q[3]", stat: final, during: [7.9 s, 7.99 s]}
