#include "models/devices/glove_model.h"

#include <cmath>

#include "models/devices/postures.h"
#include "components/kernel/value.h"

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
      memory_(this, "memory", "the lagged angle per sensor and the time of the last activation",
              {.lagged = std::vector<double>(static_cast<size_t>(cal_.sensors()))}) {}

void GloveSim::evaluate(Context& ctx) {
  const JointAngles& u = hand_rad_.get();
  const Memory& was = memory_.get();
  std::vector<double>& lagged = memory_.next().lagged;
  const double dt_s = (ctx.now() - Time{was.t_ns}).to_seconds();
  const double alpha = !was.started || lag_s_ == 0 ? 1.0 : 1.0 - std::exp(-dt_s / lag_s_);
  auto& raw = raw_counts_.value();
  auto& angles = angles_rad_.value();
  for (int i = 0; i < cal_.sensors(); ++i) {
    const double target = u[cal_.sensor_joints()[i]];
    const double y = was.lagged[i];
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

void GloveSim::update(Context& ctx) {
  memory_.next().started = true;
  memory_.next().t_ns = ctx.now().ns;
}

}  // namespace tactus::devices
