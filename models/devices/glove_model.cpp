#include "models/devices/glove_model.h"

#include <cmath>

#include "components/kernel/value.h"
#include "models/devices/postures.h"

namespace tactus::devices {
namespace {

GloveCalibration calibration_of(Config& cfg) {
  const int64_t sensors = cfg.integer(
      "sensors", 18, "", "sensor count: 18 (CyberTouch, no DIP sensors) or 22", {18, 22});
  return calibration_param(cfg, static_cast<int>(sensors), "the simulated glove (`sensors`)");
}

}  // namespace

GloveSim::GloveSim(Config& cfg)
    : Component(cfg),
      cal_(calibration_of(cfg)),
      lag_s_(cfg.number("lag_s", 0.005, "s", "time constant of each sensor's first-order lag",
                        at_least(0))),
      noise_counts_(cfg.number("noise_counts", 0.5, "counts", "sensor noise (σ) before rounding",
                               at_least(0))),
      wrist_switch_(cfg.flag("wrist_switch", false, "the wrist switch is on (and so the light)")),
      rng_(make_rng("noise")),
      hand_rad_(this, {"hand_rad", "rad", "", "the hand wearing the glove"},
                find_posture("open")->rad),
      raw_counts_(this, {"raw_counts", "", "", "sensor bytes, 1..255, record order"},
                  std::vector<uint8_t>(cal_.sensors(), 1)),
      angles_rad_(this, {"angles_rad", "rad", "", "calibrated sensor angles, record order"},
                  std::vector<double>(cal_.sensors(), 0.0)),
      status_(this, {"status", "", "", "connected, wrist switch, light"}),
      sample_time_ns_(this, {"sample_time_ns", "ns", "", "when the delivered sample was taken"}),
      health_(this, {"health", "", "", "ok; samples counts the activations"}),
      lagged_rad_(this, "lagged_rad", "per sensor, the lagged joint angle it measured",
                  std::vector<double>(static_cast<size_t>(cal_.sensors()))) {}

void GloveSim::evaluate(Context& ctx) {
  const JointAngles& u = hand_rad_.get();
  const std::vector<double>& was = lagged_rad_.get();
  std::vector<double>& lagged = lagged_rad_.next();
  const std::optional<Time> t_prev = ctx.previous();
  const double dt_s = t_prev ? (ctx.now() - *t_prev).to_seconds() : 0;
  const double alpha = !t_prev || lag_s_ == 0 ? 1.0 : 1.0 - std::exp(-dt_s / lag_s_);
  auto& raw = raw_counts_.value();
  auto& angles = angles_rad_.value();
  for (int i = 0; i < cal_.sensors(); ++i) {
    const double target = u[cal_.sensor_joints()[i]];
    const double y = was[i];
    lagged[i] = alpha == 1.0 ? target : y + alpha * (target - y);
    const double noise = noise_counts_ > 0 ? noise_counts_ * rng_.normal() : 0.0;
    raw[i] = quantise_counts(cal_.raw(i, lagged[i]) + noise);
    angles[i] = cal_.angle(i, raw[i]);
  }
  status_.set({true, wrist_switch_, wrist_switch_});
  sample_time_ns_.set(ctx.now().ns);
  Health h;
  h.samples = static_cast<uint64_t>(ctx.activation()) + 1;
  health_.set(h);
}

}  // namespace tactus::devices
