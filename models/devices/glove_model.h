// glove.sim — a simulated CyberGlove (contract "glove", devices/contracts.h).
//
// Per sensor i measuring joint j = calibration.sensor_joints()[i], at each activation t_k:
//   lag        y_k = y_{k−1} + (1 − exp(−Δt/lag_s)) (u_k − y_{k−1}),  Δt = t_k − t_{k−1}, y_0 = u_0
//              (exact when the joint angle u is constant over (t_{k−1}, t_k]; lag_s = 0: y = u)
//   noise      r = calibration.raw(i, y_k) + noise_counts · N(0, 1)   (stream "noise")
//   quantise   raw_counts[i] = round(r) clamped to 1..255
//   calibrate  angles_rad[i] = calibration.angle(i, raw_counts[i])
//
// Rate: from the schedule (the real glove streams at ~100–150 Hz). Feedthrough: all outputs
// from hand_rad. State `lagged_rad`: y_{k−1} per sensor (the last activation's time is the
// kernel's, Context::previous()).
// Ports:
//   in  hand_rad        f64[22]              unit "rad"  frame -
//       the hand wearing the glove (JointAngles; default: `open`)
//   out raw_counts      [u8]                 unit ""     frame -
//       sensor bytes, record order (18 or 22)
//   out angles_rad      [f64]                unit "rad"  frame -
//       calibrated angles, record order (18 or 22)
//   out status          devices.GloveStatus  unit ""     frame -
//       connected, wrist_switch (param), light = switch
//   out sample_time_ns  i64                  unit "ns"   frame -
//       the activation time (the sample is taken now)
//   out health          devices.Health       unit ""     frame -
//       ok, age 0, samples = activations so far
// Parameters:
//   sensors       default 18       unit ""        range {18, 22}
//       sensor count: 18 (CyberTouch, no DIP sensors) or 22
//   calibration   default ""       unit ""        range -
//       calibration file (format: docs/devices.md); "": the default
//   hand          default "right"  unit ""        range {right, left}
//       used without a calibration
//   lag_s         default 0.005    unit "s"       range [0, inf)
//       time constant of each sensor's first-order lag
//   noise_counts  default 0.5      unit "counts"  range [0, inf)
//       sensor noise (σ) before rounding
//   wrist_switch  default false    unit ""        range -
//       the wrist switch is on (and so the light)
#pragma once

#include <vector>

#include "components/devices/calibration.h"
#include "components/devices/types.h"
#include "components/kernel/component.h"

namespace tactus::devices {

class GloveSim final : public Component {
 public:
  explicit GloveSim(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  GloveCalibration cal_;
  double lag_s_, noise_counts_;
  bool wrist_switch_;
  Rng& rng_;
  Input<JointAngles> hand_rad_;
  Output<std::vector<uint8_t>> raw_counts_;
  Output<std::vector<double>> angles_rad_;
  Output<GloveStatus> status_;
  Output<int64_t> sample_time_ns_;
  Output<Health> health_;
  State<std::vector<double>> lagged_rad_;  // per sensor: the lagged joint angle it measured
};

}  // namespace tactus::devices
