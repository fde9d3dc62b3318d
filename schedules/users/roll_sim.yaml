# Issue 18 item 3, dextrous manipulation in the physical mode: a virtual user pinches a spool
# lying on a flat table (a 15 mm marker welded between two 40 mm balls it lies on, 10 g in all,
# its axis 20 mm above the table so the fingertips clear it: scenes/roll.yaml) across the
# marker's axis between thumb and index from above, lifts it 5 cm, holds it, rolls it between
# thumb and index about its own axis by finger motion alone (`roll 90 deg`: models/users/roll.h,
# docs/users.md Roll) and holds it 1 s. The user is user number `seed` of the default
# population (docs/users.md). What differs from users/cube_table_sim.yaml (whose hand, devices
# and classifier this is):
#   no grasp.coupling: nothing pulls the marker; the simulated fingers (physics.ode hand_mode
#     simulated) hold it by the friction of their contacts alone (classifier hold: friction,
#     soft fingertips torsional_friction_m 0.003 m, docs/grasp.md)
#   user.hand_seen: the user sees the drawn (simulated) hand, for the hold after the roll (the
#     digits go to the drawn ones' posture plus the pinch's squeeze, docs/users.md Roll)
#   the scene: skin's spin_resistance_m 0.003 gives the physics the same torsional friction as
#     the classifier assumes
# The pinch of a cylinder or capsule is placed for the roll (models/users/pinch.h, docs/users.md
# Roll: the pads on the two horizontal points of its section, the closing axis across its
# axis), so the roll's axis lies near the marker's own and the tips need θ·d between them
# (24 mm for 90° at 15 mm). The spool's balls and the 15 mm were chosen on development users
# 10001-10040 (docs/experiments.md, "Dextrous roll (issue 18 item 3)"); a sweep's table counts
# the first expectation that fails per user (schedules/sweeps/users_roll.yaml). The 5 cm cube
# the roll was first tried on is users/roll_cube_sim.yaml.
tactus: 1
run: {duration: 8 s, seed: 1}
instances:
  - name: user
    impl: user.task
    rate: 600 Hz
    params:
      scene: scenes/roll.yaml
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
    params: {scene: scenes/roll.yaml, hand_mode: simulated}
  # release_steps 20 (100 ms), as in schedules/paper/bunny.yaml: at the tracker's specification
  # noise the single contacts of a held object flicker; a held grasp survives that.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/roll.yaml, release_steps: 20, release_rule: contact,
             hold: friction, torsional_friction_m: 0.003,
             patch_radius_m: 0.005, min_regions: 2}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
    params: {source: stretch}
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: scenes/roll.yaml, hand_skin: ../../models/assets/hand,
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
