# Grasping (the paper's sections 3.1 and 4.1-4.2): the scripted user picks up a cube from a
# table, carries it and throws it, then does the same with a ball resting on a post. The
# grasp classifier recognises each force-closed grasp; from then on the hand no longer pushes
# the object and the impedance coupling (equation 7) pulls it to its place in the hand; when
# the hand opens during the throw the object is released with the hand's velocity and flies
# under gravity and contacts only.
#
# The hand is palm down (rpy 90, 0, -90 deg: fingers along +x, thumb toward +y). The closing
# postures were fitted to each object offline: every finger, the thumb and the palm press 2 to
# 3 mm into it (tests/components/grasp/classifier_test.cpp checks the closure they give).
#
# `--frames out/grasp` renders it headless (docs/rendering.md). The same file runs with the real
# adapters against emulators, or replayed (docs/devices.md):
#   ./tactus run schedules/grasp.yaml --impl glove=glove.hw.cyberglove \
#       --impl tracker=tracker.hw.fastrak --impl touch=haptic.hw.cybertouch
tactus: 1
run: {duration: 7.5 s, seed: 3}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        # The cube: down over it with the hand open, close, lift, then throw forward.
        - {at: 0 s, posture: open, wrist: {p_m: [0.3903, -0.1394, 0.60], rpy_rad: [1.5708, 0, -1.5708]}}
        - {at: 0.6 s, wrist: {p_m: [0.3903, -0.1394, 0.4608]}}
        - {at: 0.7 s}
        - {at: 1.2 s, joints: {thumb_roll: 0.900, thumb_mcp: 0.400, thumb_ip: 0.400, thumb_abd: 0.700,
            index_mcp: 1.227, index_pip: 1.364, middle_mcp: 1.132, middle_pip: 1.258,
            ring_mcp: 0.794, ring_pip: 0.878, little_mcp: 1.071, little_pip: 1.178}}
        - {at: 1.5 s}
        - {at: 2.1 s, wrist: {p_m: [0.30, -0.10, 0.62]}}
        - {at: 2.4 s}
        - {at: 2.8 s, posture: open, wrist: {p_m: [0.70, -0.10, 0.70]}}
        # The ball: over the post, down, close around it, lift, throw.
        - {at: 3.6 s, wrist: {p_m: [0.3903, 0.1606, 0.62]}}
        - {at: 4.2 s, wrist: {p_m: [0.3903, 0.1606, 0.4908]}}
        - {at: 4.3 s}
        - {at: 4.8 s, joints: {thumb_roll: 1.086, thumb_mcp: 0.480, thumb_ip: 0.480, thumb_abd: 0.727,
            index_mcp: 0.995, index_pip: 1.106, middle_mcp: 0.916, middle_pip: 1.018,
            ring_mcp: 0.849, ring_pip: 0.938, little_mcp: 0.782, little_pip: 0.860}}
        - {at: 5.1 s}
        - {at: 5.7 s, wrist: {p_m: [0.30, 0.10, 0.62]}}
        - {at: 6.0 s}
        - {at: 6.4 s, posture: open, wrist: {p_m: [0.70, 0.10, 0.70]}}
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
    params: {scene: scenes/grasp.yaml}
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    # release_steps 8 (default 5): the held ball's closure flickers for a few steps while the
    # hand holds still before the throw, which released and regrasped it at 3 of seeds 1-6
    # (issue 19's defaults and the old ones alike); 8 steps (40 ms) bridge it at 5 of the 6
    # and still release by lost closure, not by the open rule, in the throw (10 did not).
    params: {scene: scenes/grasp.yaml, release_steps: 8}
  - name: couple_cube
    impl: grasp.coupling
    params: {scene: scenes/grasp.yaml, object: cube}
  - name: couple_ball
    impl: grasp.coupling
    params: {scene: scenes/grasp.yaml, object: ball}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params: {scene: scenes/grasp.yaml, camera_eye_m: [1.05, -0.75, 0.75],
             camera_target_m: [0.42, 0.0, 0.48], camera_fov_deg: 35,
             hand_skin: ../models/assets/hand}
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
  - world.ball -> grasp.ball_state
  - grasp.collisions_off -> world.collisions_off
  - grasp.cube -> couple_cube.grasp
  - world.cube -> couple_cube.object
  - hand.palm_frame -> couple_cube.palm
  - hand.wrist -> couple_cube.wrist
  - hand.v_m_s -> couple_cube.v_m_s
  - hand.w_rad_s -> couple_cube.w_rad_s
  - couple_cube.wrench -> world.cube_wrench
  - grasp.ball -> couple_ball.grasp
  - world.ball -> couple_ball.object
  - hand.palm_frame -> couple_ball.palm
  - hand.wrist -> couple_ball.wrist
  - hand.v_m_s -> couple_ball.v_m_s
  - hand.w_rad_s -> couple_ball.w_rad_s
  - couple_ball.wrench -> world.ball_wrench
  - world.contacts -> haptics.contacts
  - haptics.amplitude -> touch.amplitude
expect:
  - {name: the cube is grasped as the hand closes, event: grasp, source: grasp, during: [1.0 s, 1.3 s], count: 1}
  - {name: the ball is grasped as the hand closes, event: grasp, source: grasp, during: [4.5 s, 4.9 s], count: 1}
  - {name: two grasps in all, event: grasp, source: grasp, count: 2}
  - {name: the cube is released as the hand opens in the throw, event: release, source: grasp, during: [2.4 s, 2.8 s], count: 1}
  - {name: the ball is released as the hand opens in the throw, event: release, source: grasp, during: [5.9 s, 6.4 s], count: 1}
  - {name: two releases in all, event: release, source: grasp, count: 2}
  - {name: the cube stays held until the throw, port: grasp.cube, field: held, during: [1.3 s, 2.4 s], min: 1, max: 1}
  - {name: the coupling lifts the cube 15 cm with the hand, port: world.cube, field: "p_m[2]", during: [2.1 s, 2.4 s], min: 0.56, max: 0.60}
  - {name: the thrown cube flies forward, port: world.cube, field: "v_m_s[0]", during: [2.65 s, 2.85 s], min: 0.5}
  - {name: the cube lands well ahead of its post, port: world.cube, field: "p_m[0]", during: [3.4 s, 7.49 s], min: 0.6}
  - {name: the coupling lifts the ball with the hand, port: world.ball, field: "p_m[2]", during: [5.7 s, 6.0 s], min: 0.55, max: 0.59}
  # Issue 19's default apex bounce: the ball's bounces keep e²h instead of gaining ODE's
  # push-out height, and it ends 0.64-2.3 m out over seeds 1-6 (was min 1.0).
  - {name: the thrown ball flies forward and bounces on, port: world.ball, field: "p_m[0]", during: [7.3 s, 7.49 s], min: 0.6}
  - {name: the index vibrates while it holds the cube, port: haptics.amplitude, field: "[1]", during: [1.3 s, 2.3 s], min: 0.1}
