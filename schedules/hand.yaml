# The virtual hand on its own: a CyberTouch (18 sensors, six vibrotactile actuators) and a
# FASTRAK on the wrist drive the 22-DOF hand; its proxies touch a block, and each actuator
# vibrates in proportion to how deep its region presses. The scripted user opens and closes the
# hand, then extends one finger at a time (the others in a fist), lowers the hand until that
# fingertip presses 4 mm into the block's top, holds, and rises. The hand hangs fingers down:
# with the identity orientation the wrist frame's -z, along the fingers, is the world's -z.
# The expectations check that each press drives its own actuator, in proportion to the depth
# (gain 200 /m), and no other; the depth varies by the tracker's ~1 mm noise.
#
# The wrist heights are the block's top (0.10 m) plus each extended finger's reach below the
# wrist (thumb 0.1403, index 0.1814, middle 0.1900, ring 0.1794, little 0.1443 m for this
# hand, from hand/hand_model.h), minus the 4 mm press; tests/components/hand/hand_touch_test.cpp checks
# them against the model.
#
# The same file runs three ways, changing only implementation names (docs/devices.md):
#   ./tactus run schedules/hand.yaml                               # simulated devices
#   ./tactus run schedules/hand.yaml --impl glove=glove.hw.cyberglove \
#       --impl tracker=tracker.hw.fastrak --impl touch=haptic.hw.cybertouch \
#       --journal glove=recordings/glove.journal --journal tracker=recordings/tracker.journal \
#       --journal touch=recordings/touch.journal                   # adapters against emulators
#   ./tactus run schedules/hand.yaml --impl glove=glove.replay \
#       --impl tracker=tracker.replay --impl touch=haptic.replay   # that session, replayed
tactus: 1
run: {duration: 7.5 s, seed: 5}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        # Open, close and open the hand in the air while moving it over the block.
        - {at: 0 s, posture: open, wrist: {p_m: [0.30, 0.10, 0.45], rpy_rad: [0, 0, 0]}}
        - {at: 0.4 s, posture: power, wrist: {p_m: [0.35, 0.05, 0.42]}}
        - {at: 0.8 s, posture: open, wrist: {p_m: [0.40, 0, 0.40]}}
        # thumb: the others in a fist, down over the block, press 4 mm, hold, up
        - {at: 1.10 s, posture: fist, joints: {thumb_roll: 0, thumb_mcp: 0, thumb_ip: 0, thumb_abd: 0},
           wrist: {p_m: [0.40, 0, 0.4000]}}
        - {at: 1.40 s, wrist: {p_m: [0.40, 0, 0.2513]}}
        - {at: 1.55 s, wrist: {p_m: [0.40, 0, 0.2363]}}
        - {at: 1.85 s, wrist: {p_m: [0.40, 0, 0.2363]}}
        - {at: 2.05 s, wrist: {p_m: [0.40, 0, 0.4000]}}
        # index: the others in a fist, down over the block, press 4 mm, hold, up
        - {at: 2.35 s, posture: fist, joints: {index_mcp: 0, index_pip: 0, index_dip: 0},
           wrist: {p_m: [0.40, 0, 0.4000]}}
        - {at: 2.65 s, wrist: {p_m: [0.40, 0, 0.2924]}}
        - {at: 2.80 s, wrist: {p_m: [0.40, 0, 0.2774]}}
        - {at: 3.10 s, wrist: {p_m: [0.40, 0, 0.2774]}}
        - {at: 3.30 s, wrist: {p_m: [0.40, 0, 0.4000]}}
        # middle: the others in a fist, down over the block, press 4 mm, hold, up
        - {at: 3.60 s, posture: fist, joints: {middle_mcp: 0, middle_pip: 0, middle_dip: 0},
           wrist: {p_m: [0.40, 0, 0.4000]}}
        - {at: 3.90 s, wrist: {p_m: [0.40, 0, 0.3010]}}
        - {at: 4.05 s, wrist: {p_m: [0.40, 0, 0.2860]}}
        - {at: 4.35 s, wrist: {p_m: [0.40, 0, 0.2860]}}
        - {at: 4.55 s, wrist: {p_m: [0.40, 0, 0.4000]}}
        # ring: the others in a fist, down over the block, press 4 mm, hold, up
        - {at: 4.85 s, posture: fist, joints: {ring_mcp: 0, ring_pip: 0, ring_dip: 0},
           wrist: {p_m: [0.40, 0, 0.4000]}}
        - {at: 5.15 s, wrist: {p_m: [0.40, 0, 0.2904]}}
        - {at: 5.30 s, wrist: {p_m: [0.40, 0, 0.2754]}}
        - {at: 5.60 s, wrist: {p_m: [0.40, 0, 0.2754]}}
        - {at: 5.80 s, wrist: {p_m: [0.40, 0, 0.4000]}}
        # little: the others in a fist, down over the block, press 4 mm, hold, up
        - {at: 6.10 s, posture: fist, joints: {little_mcp: 0, little_pip: 0, little_dip: 0},
           wrist: {p_m: [0.40, 0, 0.4000]}}
        - {at: 6.40 s, wrist: {p_m: [0.40, 0, 0.2553]}}
        - {at: 6.55 s, wrist: {p_m: [0.40, 0, 0.2403]}}
        - {at: 6.85 s, wrist: {p_m: [0.40, 0, 0.2403]}}
        - {at: 7.05 s, wrist: {p_m: [0.40, 0, 0.4000]}}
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
    rate: 200 Hz          # the physics step
    params: {sensors: 18, length_m: 0.19, breadth_m: 0.085, hand: right}
  - name: world
    impl: physics.ode
    params: {scene: scenes/hand_touch.yaml}
  - name: haptics
    impl: haptics.penetration
    rate: 200 Hz
    params: {gain_per_m: 200}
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
  - world.contacts -> haptics.contacts
  - haptics.amplitude -> touch.amplitude
expect:
  - {name: nothing vibrates before the thumb presses, port: haptics.active,
     during: [0.00 s, 1.40 s], min: 0, max: 0}
  - {name: the thumb alone vibrates while it presses, port: haptics.active,
     during: [1.60 s, 1.85 s], min: 1, max: 1}
  - {name: the thumb presses about 4 mm, port: haptics.depth_m, field: "[0]",
     during: [1.60 s, 1.85 s], min: 0.001, max: 0.007}
  - {name: the thumb's amplitude is 200/m x its depth, port: haptics.amplitude, field: "[0]",
     during: [1.60 s, 1.85 s], min: 0.2, max: 1}
  - {name: the thumb's motor gets the command, port: touch.acknowledged, field: "[0]",
     during: [1.62 s, 1.85 s], min: 0.2, max: 1}
  - {name: nothing vibrates before the index presses, port: haptics.active,
     during: [1.95 s, 2.65 s], min: 0, max: 0}
  - {name: the index alone vibrates while it presses, port: haptics.active,
     during: [2.85 s, 3.10 s], min: 2, max: 2}
  - {name: the index presses about 4 mm, port: haptics.depth_m, field: "[1]",
     during: [2.85 s, 3.10 s], min: 0.001, max: 0.007}
  - {name: the index's amplitude is 200/m x its depth, port: haptics.amplitude, field: "[1]",
     during: [2.85 s, 3.10 s], min: 0.2, max: 1}
  - {name: the index's motor gets the command, port: touch.acknowledged, field: "[1]",
     during: [2.87 s, 3.10 s], min: 0.2, max: 1}
  - {name: nothing vibrates before the middle presses, port: haptics.active,
     during: [3.20 s, 3.90 s], min: 0, max: 0}
  - {name: the middle alone vibrates while it presses, port: haptics.active,
     during: [4.10 s, 4.35 s], min: 4, max: 4}
  - {name: the middle presses about 4 mm, port: haptics.depth_m, field: "[2]",
     during: [4.10 s, 4.35 s], min: 0.001, max: 0.007}
  - {name: the middle's amplitude is 200/m x its depth, port: haptics.amplitude, field: "[2]",
     during: [4.10 s, 4.35 s], min: 0.2, max: 1}
  - {name: the middle's motor gets the command, port: touch.acknowledged, field: "[2]",
     during: [4.12 s, 4.35 s], min: 0.2, max: 1}
  - {name: nothing vibrates before the ring presses, port: haptics.active,
     during: [4.45 s, 5.15 s], min: 0, max: 0}
  - {name: the ring alone vibrates while it presses, port: haptics.active,
     during: [5.35 s, 5.60 s], min: 8, max: 8}
  - {name: the ring presses about 4 mm, port: haptics.depth_m, field: "[3]",
     during: [5.35 s, 5.60 s], min: 0.001, max: 0.007}
  - {name: the ring's amplitude is 200/m x its depth, port: haptics.amplitude, field: "[3]",
     during: [5.35 s, 5.60 s], min: 0.2, max: 1}
  - {name: the ring's motor gets the command, port: touch.acknowledged, field: "[3]",
     during: [5.37 s, 5.60 s], min: 0.2, max: 1}
  - {name: nothing vibrates before the little presses, port: haptics.active,
     during: [5.70 s, 6.40 s], min: 0, max: 0}
  - {name: the little alone vibrates while it presses, port: haptics.active,
     during: [6.60 s, 6.85 s], min: 16, max: 16}
  - {name: the little presses about 4 mm, port: haptics.depth_m, field: "[4]",
     during: [6.60 s, 6.85 s], min: 0.001, max: 0.007}
  - {name: the little's amplitude is 200/m x its depth, port: haptics.amplitude, field: "[4]",
     during: [6.60 s, 6.85 s], min: 0.2, max: 1}
  - {name: the little's motor gets the command, port: touch.acknowledged, field: "[4]",
     during: [6.62 s, 6.85 s], min: 0.2, max: 1}
  - {name: nothing vibrates after the last press, port: haptics.active,
     during: [6.95 s, 7.49 s], min: 0, max: 0}
  - {name: the palm never vibrates, port: touch.acknowledged, field: "[5]",
     during: [0 s, 7.49 s], min: 0, max: 0}
