# users/lift.yaml with the simulation-controlled hand (issue 18; docs/scenes.md, "Simulated
# hand"; docs/experiments.md). The same user, devices, scene and expectations; only this differs:
#   world: hand_mode simulated — the tracked hand (hand.proxies) is the target of a dynamic hand
#     that what it touches stops; the coupling follows the simulated palm (world.hand_*)
#   grasp: release_rule contact (docs/grasp.md: any hand contact keeps a held object); hold
#     friction: no collisions_off pairs, so the simulated fingers stay on the surface of what the
#     coupling holds (with `coupling` they sink into it: 12 mm deep on average, 48 mm at worst)
#     torsional_friction_m 0.003 m: soft fingertips (docs/grasp.md): γ = (2/3) μ a for skin
#     (μ 1) over a 5 mm contact radius, so two opposed digits can close a grasp
#     patch_radius_m 0.005 m: the same 5 mm patch on a box's edge or corner pushes on both faces
#     min_regions 2: a grasp needs two hand regions on the object (one only pushes)
#   couple: velocity_window 100 ms (the tracker's noise quietened 7x), gravity_compensation
#   haptics: source stretch — vibration follows how far the tracked hand is pushed in
#   camera: draws the simulated hand, the tracked one as a ghost
#
# The paper's lift (schedules/paper/lift.yaml, section 4.3) unstaged (issue 18 item 4): a
# virtual user picks the 5 cm cube off a flat table, lifts it 10 cm, carries it over the lift's
# platform beside the table, puts it down there and lets go; the platform, held by a spring
# preloaded with its own weight, sinks by m g / k under the cube. The user (user.task,
# models/users/task_user.h) is user number `seed` of the default population (docs/users.md);
# nothing below is a coordinate: the tasks name the scene's bodies.
#
# Whether the task succeeds depends on the user: the expectations say so (exit 0 or 1), the
# user's own outcomes first, then the platform's sink, checked independently at the end.
# Devices at their specification noise; the same file runs with the emulators or replayed, as
# schedules/users/cube_table.yaml says.
tactus: 1
run: {duration: 10 s, seed: 1}
instances:
  - name: user
    impl: user.task
    rate: 600 Hz
    params:
      scene: scenes/lift.yaml
      tasks:
        - grasp cube power above
        - lift 10 cm
        - carry to platform
        - place on platform
        - wait 1.5 s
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
    params: {scene: scenes/lift.yaml, hand_mode: simulated}
  # release_steps 20 (100 ms), as in schedules/paper/bunny.yaml: at the tracker's specification
  # noise the single contacts of a held object flicker; a held grasp survives that.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/lift.yaml, objects: cube, release_steps: 20, release_rule: contact,
             hold: friction, torsional_friction_m: 0.003,
             patch_radius_m: 0.005, min_regions: 2}
  - name: couple
    impl: grasp.coupling
    params: {scene: scenes/lift.yaml, object: cube, velocity_window: 100 ms,
             gravity_compensation: true}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
    params: {source: stretch}
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: scenes/lift.yaml, hand_skin: ../../models/assets/hand,
             camera_eye_m: [1.15, -0.6, 0.8], camera_target_m: [0.42, 0.05, 0.42],
             camera_fov_deg: 35,
             colours: {cube: [0.15, 0.3, 0.9], platform: [0.85, 0.15, 0.1], shaft: [0.4, 0.4, 0.45]}}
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
  - world.hand_palm_frame -> couple.palm
  - world.hand_wrist -> couple.wrist
  - world.hand_v_m_s -> couple.v_m_s
  - world.hand_w_rad_s -> couple.w_rad_s
  - couple.wrench -> world.cube_wrench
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
# The sink: the cube's m = 0.15 kg on the spring's k = 30 N/m (scenes/lift.yaml) settles the
# platform by m g / k = 0.04905 m below its start x0 = 0.39 m. Within 5 % (0.04660 .. 0.05150 m)
# its centre is at 0.3385 .. 0.3434 m and the cube's, 0.01 + 0.025 m above, at 0.3735 ..
# 0.3784 m. Critically damped with the cube (8.16 rad/s), it is within 1 % of rest 0.81 s after
# the release; the slowest users let go before 7 s, so the last 0.1 s of the run is settled.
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
  - {name: the loaded platform sank by m g / k, port: world.platform, field: "p_m[2]", during: [9.9 s, 9.99 s], min: 0.3385, max: 0.3434}
  - {name: the cube rests on the sunk platform, port: world.cube, field: "p_m[2]", during: [9.9 s, 9.99 s], min: 0.3735, max: 0.3784}
