# Ballistic motion (the paper's section 4.1, figure 3): the scripted user grasps a ball, throws
# it at a wall of boxes, and does so three times, one ball after the other. Each release gives
# the ball the hand's velocity; it flies under gravity and contacts only, knocks bricks out of
# the wall and bounces on the ground (rubber, restitution 0.5). Scene:
# schedules/paper/scenes/throw.yaml.
#
# The user, per ball (hand palm down, rpy 90, 0, -90 deg: fingers along +x, thumb toward +y):
# down over the ball with the hand open (0.6 s), close on it (0.4 s; the posture fitted for
# the ball of schedules/grasp.yaml, 0.15 rad deeper at every joint so that the grasp survives
# the throw's acceleration), lift and draw back to x = 0.2 m (0.5 s), then throw: one 0.3 s
# minimum-jerk stroke of 0.52 m forward and 4 cm up (peak speed 1.875 x 0.52 / 0.3 = 3.25 m/s)
# during which the hand opens fully. The release is the classifier's open-hand rule: it fires
# when the mean finger flexion has fallen open_release_rad (0.2) below its value at the grasp,
# about a third into the stroke, while the hand still accelerates (2.4 to 3.2 m/s). The
# classifier's grasp_steps 8 and release_steps 10 keep the fingers, still in contact while
# they open, from re-grasping the ball, and the closure flickers of the carry from dropping it.
# The tracker runs at 100 Hz (the FASTRAK gives up to 120 Hz to one station), so that its
# samples fall on the 5 ms physics lattice and the hand's velocity, a rate over each sample
# interval, is regular during the stroke; its update_Hz is 100 too, so that each sample is
# stamped when its pose was read (hand.kinematics dates its rates by the stamps).
#
# tests/paper/paper_schedule_test.cpp checks what `expect:` cannot: each release velocity
# equals the hand's at the ball's centre within 1 %, bricks are knocked down, every ball
# bounces on the ground.
#
# `--frames out/throw` renders it headless (docs/rendering.md). The same file runs with the
# real adapters against emulators, or replayed (docs/devices.md); tests/cli/variants_test.sh
# runs all three:
#   ./tactus run schedules/paper/throw.yaml --frames out/throw
#   ./tactus run schedules/paper/throw.yaml --impl glove=glove.hw.cyberglove \
#       --impl tracker=tracker.hw.fastrak --impl touch=haptic.hw.cybertouch
tactus: 1
run: {duration: 9 s, seed: 5}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        # ball1 (y = -0.18 m), thrown from 2.0 s to 2.3 s.
        - {at: 0 s, posture: open, wrist: {p_m: [0.3903, -0.1694, 0.62], rpy_rad: [1.5708, 0, -1.5708]}}
        - {at: 0.2 s}
        - {at: 0.8 s, wrist: {p_m: [0.3903, -0.1694, 0.4908]}}
        - {at: 0.9 s}
        - {at: 1.3 s, joints: &closed {thumb_roll: 1.236, thumb_mcp: 0.630, thumb_ip: 0.630, thumb_abd: 0.877,
            index_mcp: 1.145, index_pip: 1.256, middle_mcp: 1.066, middle_pip: 1.168,
            ring_mcp: 0.999, ring_pip: 1.088, little_mcp: 0.932, little_pip: 1.010}}
        - {at: 1.5 s}
        - {at: 2.0 s, wrist: {p_m: [0.20, -0.1694, 0.54]}}
        - {at: 2.3 s, posture: open, wrist: {p_m: [0.72, -0.1694, 0.58]}}
        # ball2 (y = 0), thrown from 4.7 s to 5.0 s.
        - {at: 2.9 s, wrist: {p_m: [0.3903, 0.0106, 0.62]}}
        - {at: 3.5 s, wrist: {p_m: [0.3903, 0.0106, 0.4908]}}
        - {at: 3.6 s}
        - {at: 4.0 s, joints: *closed}
        - {at: 4.2 s}
        - {at: 4.7 s, wrist: {p_m: [0.20, 0.0106, 0.54]}}
        - {at: 5.0 s, posture: open, wrist: {p_m: [0.72, 0.0106, 0.58]}}
        # ball3 (y = 0.18 m), thrown from 7.4 s to 7.7 s.
        - {at: 5.6 s, wrist: {p_m: [0.3903, 0.1906, 0.62]}}
        - {at: 6.2 s, wrist: {p_m: [0.3903, 0.1906, 0.4908]}}
        - {at: 6.3 s}
        - {at: 6.7 s, joints: *closed}
        - {at: 6.9 s}
        - {at: 7.4 s, wrist: {p_m: [0.20, 0.1906, 0.54]}}
        - {at: 7.7 s, posture: open, wrist: {p_m: [0.72, 0.1906, 0.58]}}
  - name: glove
    impl: glove.sim
    rate: 100 Hz
    variants:
      glove.hw.cyberglove: {port: emulator}
      glove.replay: {file: recordings/glove.journal}
  - name: tracker
    impl: tracker.sim
    rate: 100 Hz
    variants:
      tracker.sim: {update_Hz: 100}
      tracker.hw.fastrak: {port: emulator}
      tracker.replay: {file: recordings/tracker.journal}
  - name: hand
    impl: hand.kinematics
    rate: 200 Hz
    params: {sensors: 18, length_m: 0.19, breadth_m: 0.085, hand: right}
  - name: world
    impl: physics.ode
    params: {scene: scenes/throw.yaml}
  - name: grasp
    impl: grasp.classifier
    rate: 200 Hz
    params: {scene: scenes/throw.yaml, objects: ball1 ball2 ball3, grasp_steps: 8,
             release_steps: 10, open_release_rad: 0.2}
  - name: couple_ball1
    impl: grasp.coupling
    params: {scene: scenes/throw.yaml, object: ball1}
  - name: couple_ball2
    impl: grasp.coupling
    params: {scene: scenes/throw.yaml, object: ball2}
  - name: couple_ball3
    impl: grasp.coupling
    params: {scene: scenes/throw.yaml, object: ball3}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
  - name: camera          # for `--frames DIR` (docs/rendering.md); draws nothing otherwise
    impl: viz.frames
    params:
      scene: scenes/throw.yaml
      hand_skin: ../../models/assets/hand   # the skinned MIT hand instead of the proxies
      camera_eye_m: [-0.05, -1.2, 0.85]
      camera_target_m: [0.62, 0.02, 0.28]
      camera_fov_deg: 40
      show_contacts: false   # the wall's resting contacts would cover it
      show_normals: false
      colours: {ball1: [0.95, 0.45, 0.10], ball2: [0.95, 0.80, 0.15], ball3: [0.25, 0.55, 0.90],
                post1: [0.55, 0.47, 0.38], post2: [0.55, 0.47, 0.38], post3: [0.55, 0.47, 0.38],
                seat1_1: [0.55, 0.47, 0.38], seat1_2: [0.55, 0.47, 0.38], seat1_3: [0.55, 0.47, 0.38],
                seat2_1: [0.55, 0.47, 0.38], seat2_2: [0.55, 0.47, 0.38], seat2_3: [0.55, 0.47, 0.38],
                seat3_1: [0.55, 0.47, 0.38], seat3_2: [0.55, 0.47, 0.38], seat3_3: [0.55, 0.47, 0.38],
                brick0_0: [0.70, 0.30, 0.22], brick0_1: [0.84, 0.52, 0.36], brick0_2: [0.70, 0.30, 0.22],
                brick0_3: [0.84, 0.52, 0.36], brick0_4: [0.70, 0.30, 0.22], brick1_0: [0.84, 0.52, 0.36],
                brick1_1: [0.70, 0.30, 0.22], brick1_2: [0.84, 0.52, 0.36], brick1_3: [0.70, 0.30, 0.22],
                brick1_4: [0.84, 0.52, 0.36], brick1_5: [0.70, 0.30, 0.22], brick2_0: [0.70, 0.30, 0.22],
                brick2_1: [0.84, 0.52, 0.36], brick2_2: [0.70, 0.30, 0.22], brick2_3: [0.84, 0.52, 0.36],
                brick2_4: [0.70, 0.30, 0.22], brick3_0: [0.84, 0.52, 0.36], brick3_1: [0.70, 0.30, 0.22],
                brick3_2: [0.84, 0.52, 0.36], brick3_3: [0.70, 0.30, 0.22], brick3_4: [0.84, 0.52, 0.36],
                brick3_5: [0.70, 0.30, 0.22], brick4_0: [0.70, 0.30, 0.22], brick4_1: [0.84, 0.52, 0.36],
                brick4_2: [0.70, 0.30, 0.22], brick4_3: [0.84, 0.52, 0.36], brick4_4: [0.70, 0.30, 0.22],
                brick5_0: [0.84, 0.52, 0.36], brick5_1: [0.70, 0.30, 0.22], brick5_2: [0.84, 0.52, 0.36],
                brick5_3: [0.70, 0.30, 0.22], brick5_4: [0.84, 0.52, 0.36], brick5_5: [0.70, 0.30, 0.22],
                brick6_0: [0.70, 0.30, 0.22], brick6_1: [0.84, 0.52, 0.36], brick6_2: [0.70, 0.30, 0.22],
                brick6_3: [0.84, 0.52, 0.36], brick6_4: [0.70, 0.30, 0.22]}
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
  - grasp.collisions_off -> world.collisions_off
  - world.ball1 -> grasp.ball1_state
  - grasp.ball1 -> couple_ball1.grasp
  - world.ball1 -> couple_ball1.object
  - hand.palm_frame -> couple_ball1.palm
  - hand.wrist -> couple_ball1.wrist
  - hand.v_m_s -> couple_ball1.v_m_s
  - hand.w_rad_s -> couple_ball1.w_rad_s
  - couple_ball1.wrench -> world.ball1_wrench
  - world.ball2 -> grasp.ball2_state
  - grasp.ball2 -> couple_ball2.grasp
  - world.ball2 -> couple_ball2.object
  - hand.palm_frame -> couple_ball2.palm
  - hand.wrist -> couple_ball2.wrist
  - hand.v_m_s -> couple_ball2.v_m_s
  - hand.w_rad_s -> couple_ball2.w_rad_s
  - couple_ball2.wrench -> world.ball2_wrench
  - world.ball3 -> grasp.ball3_state
  - grasp.ball3 -> couple_ball3.grasp
  - world.ball3 -> couple_ball3.object
  - hand.palm_frame -> couple_ball3.palm
  - hand.wrist -> couple_ball3.wrist
  - hand.v_m_s -> couple_ball3.v_m_s
  - hand.w_rad_s -> couple_ball3.w_rad_s
  - couple_ball3.wrench -> world.ball3_wrench
  - world.contacts -> haptics.contacts
  - haptics.amplitude -> touch.amplitude
expect:
  # Each ball is grasped as the hand closes on it: between the start of the closing stroke and
  # grasp_steps (8 x 5 ms) after its end.
  - {name: ball1 is grasped as the hand closes, event: grasp, source: grasp, during: [0.9 s, 1.35 s], count: 1}
  - {name: ball2 is grasped as the hand closes, event: grasp, source: grasp, during: [3.6 s, 4.05 s], count: 1}
  - {name: ball3 is grasped as the hand closes, event: grasp, source: grasp, during: [6.3 s, 6.75 s], count: 1}
  - {name: three grasps in all, event: grasp, source: grasp, count: 3}
  - {name: ball1 stays held while carried back, port: grasp.ball1, field: held, during: [1.5 s, 2.0 s], min: 1, max: 1}
  - {name: ball2 stays held while carried back, port: grasp.ball2, field: held, during: [4.2 s, 4.7 s], min: 1, max: 1}
  - {name: ball3 stays held while carried back, port: grasp.ball3, field: held, during: [6.9 s, 7.4 s], min: 1, max: 1}
  # The fingers close 0.15 rad past the fitted posture, so the index presses into the held
  # ball: on the whole of the carry at least 0.5 mm deep, amplitude 200/m x depth >= 0.1 on
  # average. The mean, not every sample: the coupled ball moves 2-5 mm against the kinematic
  # fingers with the tracker's noise, so the index's depth varies by about 2 mm from one 5 ms
  # sample to the next, and a bound on each sample failed on most seeds (docs/experiments.md,
  # "The paper's throw at the defaults").
  - {name: the index vibrates while it holds ball1, port: haptics.amplitude, field: "[1]", during: [1.5 s, 2.0 s], stat: mean, min: 0.1}
  - {name: the index vibrates while it holds ball2, port: haptics.amplitude, field: "[1]", during: [4.2 s, 4.7 s], stat: mean, min: 0.1}
  - {name: the index vibrates while it holds ball3, port: haptics.amplitude, field: "[1]", during: [6.9 s, 7.4 s], stat: mean, min: 0.1}
  # The release: the open-hand rule fires when the mean finger flexion, 1.08 rad at the end of
  # the squeeze, has fallen 0.2 rad below its value at the grasp (up to 0.15 rad less), i.e.
  # at s(tau) = 0.19 .. 0.32 of the opening stroke: tau = 0.35 .. 0.42, 0.10 .. 0.13 s into
  # the throw, plus up to 20 ms for the glove's lag and sample period.
  - {name: ball1 is released early in the throw, event: release, source: grasp, during: [2.09 s, 2.15 s], count: 1}
  - {name: ball2 is released early in the throw, event: release, source: grasp, during: [4.79 s, 4.85 s], count: 1}
  - {name: ball3 is released early in the throw, event: release, source: grasp, during: [7.49 s, 7.55 s], count: 1}
  - {name: three releases in all, event: release, source: grasp, count: 3}
  # In flight, from 0.15 s into the throw (after the release) to 0.25 s: the ball leaves the
  # hand between x = 0.34 and 0.40 m, 0.49 to 0.51 m high, at no more than 3.4 m/s, so it
  # cannot reach the wall's front (0.96 m for its centre) before then. It is faster than
  # 2.0 m/s, the least speed at which it covers up to 0.62 m before falling the 0.46 m to the
  # ground (0.31 s), and slower than the stroke's peak speed 1.875 x 0.52 m / 0.3 s = 3.25 m/s
  # plus a margin for the hand's rotation at the ball (under 0.1 m/s). It rises at most 1 cm,
  # so over the window it stays between 0.33 m (at most 0.16 s of free fall, 0.13 m) and
  # 0.53 m (the wall's top plus its radius): it hits the wall.
  - {name: ball1 flies at the wall, port: world.ball1, field: "v_m_s[0]", during: [2.15 s, 2.25 s], min: 2.0, max: 3.4}
  - {name: ball2 flies at the wall, port: world.ball2, field: "v_m_s[0]", during: [4.85 s, 4.95 s], min: 2.0, max: 3.4}
  - {name: ball3 flies at the wall, port: world.ball3, field: "v_m_s[0]", during: [7.55 s, 7.65 s], min: 2.0, max: 3.4}
  - {name: ball1 flies low enough to hit the wall, port: world.ball1, field: "p_m[2]", during: [2.15 s, 2.25 s], min: 0.33, max: 0.53}
  - {name: ball2 flies low enough to hit the wall, port: world.ball2, field: "p_m[2]", during: [4.85 s, 4.95 s], min: 0.33, max: 0.53}
  - {name: ball3 flies low enough to hit the wall, port: world.ball3, field: "p_m[2]", during: [7.55 s, 7.65 s], min: 0.33, max: 0.53}
  # The balls wait on their seats (0.44 m) until the hand comes, whatever flies around them;
  # the wall stands (asleep: under 1 mm of creep, docs/scenes.md) until the first ball hits it
  # at 2.3 s or later, and the hits bring its top down: the centre brick of the top row
  # (0.455 m) ends more than a brick's height (0.07 m) lower.
  - {name: ball2 waits on its seat, port: world.ball2, field: "p_m[2]", during: [0 s, 3.4 s], min: 0.435, max: 0.445}
  - {name: ball3 waits on its seat, port: world.ball3, field: "p_m[2]", during: [0 s, 6.1 s], min: 0.435, max: 0.445}
  - {name: the wall stands until the first hit, port: world.brick6_2, field: "p_m[2]", during: [0 s, 2.25 s], min: 0.453, max: 0.457}
  - {name: the throws bring the top of the wall down, port: world.brick6_2, field: "p_m[2]", during: [8.9 s, 8.99 s], max: 0.385}
