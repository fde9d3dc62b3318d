#include "models/devices/tracker_model.h"

#include <cmath>

#include "components/kernel/value.h"

namespace tactus::devices {

TrackerSim::TrackerSim(Config& cfg)
    : Component(cfg),
      stations_(
          static_cast<int>(cfg.integer("stations", 1, "", "receivers in use", between(1, 4)))),
      slots_(Rate::hz(cfg.integer("update_Hz", 120, "Hz",
                                  "system update rate, shared round-robin by the stations",
                                  above(0)))),
      noise_m_(cfg.number("noise_m", 0.0008, "m", "position noise (σ) per axis", at_least(0))),
      noise_rad_(
          cfg.number("noise_rad", 0.0026, "rad", "orientation noise (σ) per axis", at_least(0))),
      range_m_(
          cfg.number("range_m", 0.76, "m", "motion box radius; beyond it error 'x'", above(0))),
      rng_(make_rng("noise")),
      last_slot_(this, "last_slot", "per station, the update slot of its latest sample (-1: none)",
                 std::vector<int64_t>(static_cast<size_t>(stations_), -1)) {
  Pose rest;
  rest.p_m = kDefaultWrist_m;
  TrackerSample none;
  none.sample_time_ns = -1;
  for (int s = 1; s <= stations_; ++s) {
    const std::string n = std::to_string(s);
    poses_.push_back(std::make_unique<Input<Pose>>(
        this, PortSpec{"pose" + n, "", "T", "station " + n + "'s receiver"}, rest));
    samples_.push_back(std::make_unique<Output<TrackerSample>>(
        this, PortSpec{"station" + n, "", "T", "station " + n + "'s latest sample"}, none));
  }
  health_ = std::make_unique<Output<Health>>(
      this, PortSpec{"health", "", "", "ok; samples = update slots so far"});
  for (int s = 0; s < stations_; ++s) set_feedthrough(*samples_[s], {poses_[s].get()});
  set_feedthrough(*health_, {});
}

TrackerSample TrackerSim::measure(const Pose& truth, Time slot) {
  TrackerSample m;
  m.p_m = truth.p_m;
  Eigen::Quaterniond q = to_eigen(truth.q).normalized();
  if (noise_m_ > 0)
    for (double& c : m.p_m) c += noise_m_ * rng_.normal();
  if (noise_rad_ > 0) {
    Eigen::Vector3d d;
    for (int i = 0; i < 3; ++i) d[i] = noise_rad_ * rng_.normal();
    q = (q * from_rotation_vector(d)).normalized();
  }
  m.q = to_quat(q);
  m.euler_rad = euler_from_quat(m.q, kTrackerEuler);
  const auto& p = truth.p_m;
  m.error = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) > range_m_ ? 'x' : ' ';
  m.sample_time_ns = slot.ns;
  return m;
}

void TrackerSim::evaluate(Context& ctx) {
  const int64_t last = slots_.first_at_or_after(ctx.now() + Duration{1}) - 1;  // slot 0 is at 0
  std::vector<int64_t>& latest = last_slot_.next();
  for (int s = 0; s < stations_; ++s) {
    if (last < s) continue;
    const int64_t mine = last - (last - s) % stations_;
    if (mine <= last_slot_.get()[s]) continue;
    samples_[s]->set(measure(poses_[s]->get(), slots_.activation(mine)));
    latest[s] = mine;
  }
  Health h;
  h.samples = static_cast<uint64_t>(last) + 1;
  h.age_ns = (ctx.now() - slots_.activation(last)).ns;
  health_->set(h);
}

}  // namespace tactus::devices
