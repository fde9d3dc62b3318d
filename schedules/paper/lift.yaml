# The virtual lift (the paper's section 4.3, figure 5): a red platform on a vertical slider
# joint, held at its start by a spring preloaded with the platform's weight, is at rest. The
# scripted user takes the blue cube from its post, carries it over the platform and lets go
# of it there; the platform sinks under the cube's weight by m g / k; the user grasps the cube
# again and lifts it away, and the platform returns to its start.
#
# The hand is palm down (rpy 90, 0, -90 deg: fingers along +x, thumb towards +y) and uses the
# closing posture fitted for schedules/grasp.yaml's cube (the same cube, post and wrist
# offset), with the middle finger flexed less so that it stays above the cube's bottom face:
# the platform is 3 cm wide so that no finger reaches it (checked offline against a
# kinematic cube: nothing of the hand enters a 10 x 3 cm platform under it).
#   0 - 1.5 s  down to the cube, close, grasp
#   2.1 - 3.9  up 9 cm, 27 cm across to the lift, down until the cube sits on the platform
#   4.0 - 4.4  open, pressing 1 cm lower so that the hand's release velocity points into
#              the platform; up and away by 4.9; the platform sinks and settles
#   5.9 - 7.4  down to the cube where it now is, close, grasp
#   7.4 - 8.0  lift it 14 cm away; the platform rises back
#
# `--frames out/lift` renders it headless (docs/rendering.md). The same file runs with the
# real adapters against emulators, or replayed (docs/devices.md, tests/cli/variants_test.sh):
#   ./tactus run schedules/paper/lift.yaml --impl glove=glove.hw.cyberglove \
#       --impl tracker=tracker.hw.fastrak --impl touch=haptic.hw.cybertouch
tactus: 1
run: {duration: 10 s, seed: 3}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        - {at: 0 s, posture: open, wrist: {p_m: [0.3903, -0.1394, 0.60], rpy_rad: [1.5708, 0, -1.5708]}}
        - {at: 0.6 s, wrist: {p_m: [0.3903, -0.1394, 0.4608]}}
        - {at: 0.7 s}
        - {at: 1.2 s, joints: {thumb_roll: 0.900, thumb_mcp: 0.400, thumb_ip: 0.400, thumb_abd: 0.700,
            index_mcp: 1.227, index_pip: 1.364, middle_mcp: 1.000, middle_pip: 1.100,
            ring_mcp: 0.794, ring_pip: 0.878, little_mcp: 1.071, little_pip: 1.178}}
        - {at: 1.5 s}
        - {at: 2.1 s, wrist: {p_m: [0.3903, -0.1394, 0.55]}}
        - {at: 3.3 s, wrist: {p_m: [0.3903, 0.1306, 0.55]}}
        - {at: 3.9 s, wrist: {p_m: [0.3903, 0.1306, 0.4623]}}
        - {at: 4.0 s}
        - {at: 4.4 s, posture: open, wrist: {p_m: [0.3903, 0.1306, 0.4523]}}
        - {at: 4.9 s, wrist: {p_m: [0.3903, 0.1306, 0.53]}}
        - {at: 5.9 s}
        # 5 mm nearer the user than at the placing: the first grasp's fingers push the cube
        # that far back in the hand, and it is put down there. 5.65 cm lower: the sink and the
        # further 6 mm to the platform's end stop, to which the palm's press pushes it.
        - {at: 6.5 s, wrist: {p_m: [0.3853, 0.1306, 0.4058]}}
        - {at: 6.6 s}
        - {at: 7.1 s, joints: {thumb_roll: 0.900, thumb_mcp: 0.400, thumb_ip: 0.400, thumb_abd: 0.700,
            index_mcp: 1.227, index_pip: 1.364, middle_mcp: 1.000, middle_pip: 1.100,
            ring_mcp: 0.794, ring_pip: 0.878, little_mcp: 1.071, little_pip: 1.178}}
        - {at: 7.4 s}
        - {at: 8.0 s, wrist: {p_m: [0.3853, 0.1306, 0.55]}}
  - name: glove
    impl: glove.sim
    rate: 100 Hz
    variants:
      glove.hw.cyberglove: {port: emulator}
      glove.replay: {file: recordings/glove.journal}
  - name: tracker
    impl: tracker.sim
    rate: 60 Hz
    variants:
      tracker.hw.fastrak: {port: emulator}
      tracker.replay: {file: recordings/tracker.journal}
  - name: hand
    impl: hand.kinematics
    rate: 200 Hz
    params: {sensors: 18, length_m: 0.19, breadth_m: 0.085, hand: right}
  - name: world
    impl: physics.ode
    params: {scene: scenes/lift.yaml}
  # Only the cube is graspable (the platform is dynamic too). release_steps 20 (100 ms, not
  # 25 ms): the simulated tracker's noise (0.8 mm per sample) makes single contacts of the
  # carried cube flicker; the open-hand rule still releases it at once.
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/lift.yaml, objects: cube, release_steps: 20}
  - name: couple
    impl: grasp.coupling
    params: {scene: scenes/lift.yaml, object: cube}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
  - name: camera
    impl: viz.frames
    params: {scene: scenes/lift.yaml, hand_skin: ../../models/assets/hand,
             camera_eye_m: [1.15, -0.3, 0.62],
             camera_target_m: [0.42, -0.01, 0.43], camera_fov_deg: 30,
             colours: {cube: [0.15, 0.3, 0.9], platform: [0.85, 0.15, 0.1], shaft: [0.4, 0.4, 0.45],
                       cube_post: [0.4, 0.4, 0.45]}}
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
# The sink: the cube's m = 0.15 kg on the spring's k = 30 N/m (scenes/lift.yaml) settles the
# platform by m g / k = 0.15 * 9.81 / 30 = 0.04905 m below its start x0 = 0.39 m; within 5 %
# (0.04660 .. 0.05150 m) its centre is at 0.3385 .. 0.3434 m, and the cube's, 0.01 + 0.025 m
# above, at 0.3735 .. 0.3784 m. With the cube, M = 0.45 kg and c = 7.35 N s/m = 2 sqrt(k M):
# critically damped at sqrt(k / M) = 8.16 rad/s, 1 % from rest (0.5 mm) 0.81 s after the
# release at about 4.2 s, so the window opens at 5.2 s. Unloaded (M = 0.3 kg, damping ratio
# 1.22), its slow pole is 5.2 /s: from the end stop, 55 mm down, it is back within 5 mm 0.5 s
# after the cube leaves it (about 7.5 s) and within 0.1 mm by 9 s. The carried cube's centre
# is 0.0358 m below the wrist (0.55 m) less its sag m g / k_T = 1.5 mm: 0.513 m.
expect:
  - {name: the cube is grasped from its post, event: grasp, source: grasp, during: [0.9 s, 1.5 s], count: 1}
  - {name: and grasped again on the sunk platform, event: grasp, source: grasp, during: [6.6 s, 7.4 s], count: 1}
  - {name: two grasps in all, event: grasp, source: grasp, count: 2}
  - {name: the cube is released onto the platform as the hand opens, event: release, source: grasp, during: [4.0 s, 4.4 s], count: 1}
  - {name: one release in all, event: release, source: grasp, count: 1}
  # The spring's preload, 0.3 kg * g, holds the empty platform at x0 (1 mm for the joint's softness).
  - {name: the counterbalanced platform rests at its start, port: world.platform, field: "p_m[2]", during: [0 s, 3.8 s], min: 0.389, max: 0.391}
  - {name: the loaded platform sinks by m g / k, port: world.platform, field: "p_m[2]", during: [5.2 s, 6.2 s], min: 0.3385, max: 0.3434}
  - {name: the cube rests on the sunk platform, port: world.cube, field: "p_m[2]", during: [5.2 s, 6.2 s], min: 0.3735, max: 0.3784}
  - {name: the cube is carried away, port: world.cube, field: "p_m[2]", during: [8.0 s, 9.99 s], min: 0.50, max: 0.53}
  - {name: the unloaded platform returns to its start, port: world.platform, field: "p_m[2]", during: [9.0 s, 9.99 s], min: 0.385, max: 0.395}
