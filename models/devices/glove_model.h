// glove.sim — a simulated CyberGlove (contract "glove", devices/contracts.h).
//
// Per sensor i measuring joint j = calibration.sensor_joints()[i], at each activation t_k:
//   lag        y_k = y_{k−1} + (1 − exp(−Δt/lag_s)) (u_k − y_{k−1}),  Δt = t_k − t_{k−1}, y_0 = u_0
//              (exact when the joint angle u is constant over (t_{k−1}, t_k]; lag_s = 0: y = u)
//   noise      r = calibration.raw(i, y_k) + noise_counts · N(0, 1)   (stream "noise")
//   quantise   raw_counts[i] = round(r) clamped to 1..255
//   calibrate  angles_rad[i] = calibration.angle(i, raw_counts[i])
//
//   in  hand_rad        JointAngles    rad  -  the hand wearing the glove (default: `open`)
//   out raw_counts      u8[18 or 22]   -    -  sensor bytes, record order
//   out angles_rad      f64[18 or 22]  rad  -  calibrated angles, record order
//   out status          GloveStatus    -    -  connected, wrist_switch (param), light = switch
//   out sample_time_ns  i64            ns   -  the activation time (the sample is taken now)
//   out health          Health         -    -  ok, age 0, samples = activations so far
// Rate: from the schedule (the real glove streams at ~100–150 Hz). Feedthrough: all outputs
// from hand_rad. Parameters: sensors, calibration, hand, lag_s, noise_counts, wrist_switch.
// State: y_{k−1} per sensor and the last activation time.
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
  void update(Context& ctx) override;

  struct Memory {
    static constexpr std::string_view type_name = "tactus.devices.GloveSimMemory";
    bool started = false;        // false until the first activation
    int64_t t_ns = 0;            // the time of the last activation
    std::vector<double> lagged;  // rad, per sensor: the lagged joint angle it measured
    template <class V>
    void visit(V& v) {
      v("started", started);
      v("t_ns", t_ns);
      v("lagged", lagged);
    }
  };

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
  State<Memory> memory_;
};

}  // namespace tactus::devices
