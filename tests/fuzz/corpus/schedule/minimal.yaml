# The smallest useful schedule: a 1 Hz sine through a 1 Hz low-pass filter.
run:
  duration: 5 s
instances:
  - name: sine
    impl: signal.sine
    rate: 100 Hz
  - name: smooth
    impl: filter.lowpass
    rate: 100 Hz
    params: {cutoff_Hz: 1}
connections:
  - sine.y -> smooth.u
# A first-order low-pass at its cut-off frequency passes 1/sqrt(2) of the amplitude.
expect:
  - name: the filter attenuates by 3 dB
    port: smooth.y
    during: [3 s, 4.99 s]
    min: -0.72
    max: 0.72
