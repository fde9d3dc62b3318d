# The simulation-controlled hand (physics.ode `hand_mode: simulated`, docs/scenes.md,
# "Simulated hand"): the tracked hand (glove and tracker through hand.kinematics) drives the
# simulated one, which the block stops. The hand hangs fingers down, the index extended and
# the others in a fist, and comes down over a static block until the TRACKED index tip is 2 cm
# inside the block's top (the wrist at 0.10 + 0.1814 - 0.02 m; 0.1814 m is the extended
# index's reach below the wrist, schedules/hand.yaml), holds and rises. The simulated fingertip
# stops at the surface while the index's stretch (how far the tracked proxies are from the
# simulated ones) grows to about the 2 cm the tracked hand goes on (1 to 3.5 cm: the straight
# finger gives at its joints as well as at the palm), and is 0 whenever the hand touches
# nothing. The press runs straight down a straight finger, so the 0.37 kg palm pushes through
# a chain down to a 1.5 g fingertip, which QuickStep at 5 ms resolves poorly (the contact went
# 5.1 mm deep, 10.6 mm with the emulated devices); 4 substeps (h = 1.25 ms) keep it within
# 1.4 mm (2.0 to 3.1 mm in two emulated runs), hence the 5 mm bound. A finger flexing into a
# table stays within 1 mm without substeps (tests/components/physics/sim_hand_test.cpp).
#   ./tactus run schedules/hand_sim.yaml
tactus: 1
run: {duration: 2.0 s, seed: 5}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        - {at: 0 s, posture: fist, joints: {index_mcp: 0, index_pip: 0, index_dip: 0},
           wrist: {p_m: [0.40, 0, 0.40], rpy_rad: [0, 0, 0]}}
        - {at: 0.30 s, wrist: {p_m: [0.40, 0, 0.40]}}
        - {at: 0.80 s, wrist: {p_m: [0.40, 0, 0.2814]}}
        - {at: 1.00 s, wrist: {p_m: [0.40, 0, 0.2614]}}
        - {at: 1.40 s, wrist: {p_m: [0.40, 0, 0.2614]}}
        - {at: 1.70 s, wrist: {p_m: [0.40, 0, 0.40]}}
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
    params: {scene: scenes/hand_sim.yaml, hand_mode: simulated, substeps: 4}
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
  - {name: nothing touches on the way down, port: world.hand_depth_m,
     during: [0 s, 0.65 s], min: 0, max: 0}
  - {name: no stretch without contact, port: world.hand_stretch_m, field: "[1]",
     during: [0 s, 0.65 s], min: 0, max: 0}
  - {name: the simulated index stops at the surface (5 mm), port: world.hand_depth_m,
     during: [0.65 s, 1.50 s], min: 0, max: 0.005}
  - {name: the index's stretch is about the tracked hand's 2 cm overshoot, port: world.hand_stretch_m,
     field: "[1]", during: [1.10 s, 1.40 s], min: 0.010, max: 0.05}
  - {name: only the index is stretched, port: world.hand_stretch_m, field: "[5]",
     during: [0 s, 1.99 s], min: 0, max: 0}
  - {name: the index vibrates while it presses, port: haptics.active,
     during: [1.00 s, 1.40 s], min: 2, max: 2}
  - {name: the hand is free again after rising, port: world.hand_stretch_m, field: "[1]",
     during: [1.80 s, 1.99 s], min: 0, max: 0}
