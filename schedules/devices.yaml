# The devices of the paper's desk: a CyberTouch glove (18 sensors, six actuators) and a
# FASTRAK on the wrist, worn by a scripted virtual user who reaches forward, closes the hand
# into a power grasp, pinches, and opens again. The vibrotactile command is a timeline here
# (the hand model drives it from contacts).
#
# The same file runs three ways, changing only implementation names:
#   ./tactus run schedules/devices.yaml                          # simulated glove, tracker, motors
#   ./tactus run schedules/devices.yaml \                         # real adapters against emulators
#       --impl glove=glove.hw.cyberglove --impl tracker=tracker.hw.fastrak \
#       --impl touch=haptic.hw.cybertouch \
#       --journal glove=recordings/glove.journal --journal tracker=recordings/tracker.journal \
#       --journal touch=recordings/touch.journal
#   ./tactus run schedules/devices.yaml \                         # the recorded session, replayed
#       --impl glove=glove.replay --impl tracker=tracker.replay --impl touch=haptic.replay
# With real hardware, change `port: emulator` to the devices' ports (docs/devices.md).
# The replay gives the recorded run's digest; the expectations hold in all three.
tactus: 1
run: {duration: 3 s, seed: 11}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        - {at: 0.2 s, posture: open, wrist: {p_m: [0.30, 0.00, -0.15], rpy_rad: [0, 0, 0]}}
        - {at: 0.8 s, posture: open, wrist: {p_m: [0.45, 0.05, -0.10], rpy_rad: [0, 0.3, 0.2]}}
        - {at: 1.2 s, posture: power}
        - {at: 1.8 s, posture: power}
        - {at: 2.1 s, posture: pinch}
        - {at: 2.5 s, posture: pinch}
        - {at: 2.8 s, posture: open}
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
  - name: touch
    impl: haptic.sim
    rate: 500 Hz
    variants:
      haptic.hw.cybertouch: {port: emulator}
      haptic.replay: {file: recordings/touch.journal}
connections:
  - user.hand_rad -> glove.hand_rad
  - user.wrist -> tracker.pose1
timeline:
  - {at: 1.2 s, set: touch.amplitude, value: [0, 0.8, 0, 0, 0, 1]}
  - {at: 1.8 s, set: touch.amplitude, value: [0, 0, 0, 0, 0, 0]}
expect:
  # Index MCP (sensor 4): straight when open, 0.9 rad in the power grasp, 0.75 in the pinch.
  - {name: index open, port: glove.angles_rad, field: "[4]", during: [0.3 s, 0.8 s], min: -0.05, max: 0.05}
  - {name: index power, port: glove.angles_rad, field: "[4]", during: [1.3 s, 1.8 s], min: 0.86, max: 0.94}
  - {name: index pinch, port: glove.angles_rad, field: "[4]", during: [2.15 s, 2.5 s], min: 0.71, max: 0.79}
  # From the glove's second activation: an emulator started by the run is polled once it has
  # been fed the hand, so the adapter's first activation has no sample yet.
  - {name: glove ok, port: glove.health, field: state, during: [0.01 s, 2.99 s], min: 0, max: 0}
  # The wrist 45 cm in front of the transmitter while the hand grasps (FASTRAK noise ~1 mm).
  - {name: wrist x, port: tracker.station1, field: "p_m[0]", during: [0.9 s, 2.9 s], min: 0.445, max: 0.455}
  - {name: wrist pitch, port: tracker.station1, field: "euler_rad[1]", during: [0.9 s, 2.9 s], min: 0.28, max: 0.32}
  # The palm actuator confirmed on while commanded, and off after.
  - {name: palm on, port: touch.acknowledged, field: "[5]", during: [1.25 s, 1.75 s], min: 1, max: 1}
  - {name: palm off, port: touch.acknowledged, field: "[5]", during: [1.9 s, 2.9 s], min: 0, max: 0}
