# users/tray_carry.yaml with the simulation-controlled hand (issue 18; docs/scenes.md, "Simulated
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
# A virtual user grips a tray (a 5 cm thick board, as schedules/paper/tray.yaml's) with a box
# on it from above, across its 10 cm width, lifts it 10 cm, carries it over the far end of the
# table and puts it down there (issue 17). No rim holds the box: a jerky carry slides it off.
# (Until issue 18's third session the grasp was from the side, on the 5 cm edge: with the tray
# flat on the table that grip needs fingers under it, through the table, and no user of 1000
# ever closed it.) `clear of box` (docs/users.md, Reach: grip site): the grip goes to the tray's
# free end nearest the hand, not onto its centre where the box sits (issue 18, fourth session:
# gripped at the centre, the index finger pushed the box off); the user reads the box's state
# (world.box -> user.box_state).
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
      scene: scenes/tray_carry.yaml
      tasks:
        - grasp tray power above clear of box
        - lift 10 cm
        - carry to far_end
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
    params: {scene: scenes/tray_carry.yaml, hand_mode: simulated}
  # release_steps 20 (100 ms), as in schedules/paper/bunny.yaml: at the tracker's specification
  # noise the single contacts of a held object flicker; a held grasp survives that.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/tray_carry.yaml, objects: tray, release_steps: 20, release_rule: contact,
             hold: friction, torsional_friction_m: 0.003,
             patch_radius_m: 0.005, min_regions: 2}
  - name: couple_tray
    impl: grasp.coupling
    params: {scene: scenes/tray_carry.yaml, object: tray, velocity_window: 100 ms,
             gravity_compensation: true}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
    params: {source: stretch}
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: scenes/tray_carry.yaml, hand_skin: ../../models/assets/hand,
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
  - world.tray -> grasp.tray_state
  - grasp.collisions_off -> world.collisions_off
  - grasp.tray -> couple_tray.grasp
  - world.tray -> couple_tray.object
  - world.hand_palm_frame -> couple_tray.palm
  - world.hand_wrist -> couple_tray.wrist
  - world.hand_v_m_s -> couple_tray.v_m_s
  - world.hand_w_rad_s -> couple_tray.w_rad_s
  - couple_tray.wrench -> world.tray_wrench
  - world.contacts -> haptics.contacts
  - world.hand_stretch_m -> haptics.stretch_m
  - world.hand_proxies -> camera.hand_proxies
  - world.hand_links -> camera.hand_links
  - hand.proxies -> camera.hand_ghost_proxies
  - hand.links -> camera.hand_ghost_links
  - haptics.amplitude -> touch.amplitude
  - haptics.amplitude -> user.amplitude
  - world.tray -> user.tray_state
  - world.box -> user.box_state
  - grasp.tray -> user.tray_grasp
# The box sits on the tray's top (0.40 + 0.05 + 0.02 = 0.47 m) and must still be on it at the
# end (a box that slid off is on the table, 0.42 m, or on the ground).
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
  - {name: the classifier grasped the tray, event: grasp, source: grasp, min_count: 1}
  - {name: the box is still on the tray at the end, port: world.box, field: "p_m[2]", during: [9.9 s, 9.99 s], min: 0.46, max: 0.48}
