#include "models/devices/tracker_model.h"

#include <algorithm>
#include <cmath>

#include "components/kernel/value.h"

namespace tactus::devices {
namespace {

// The rotation by the rotation vector v (rad).
Quat rotation(const std::array<double, 3>& v) {
  const double angle = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (angle == 0) return {1, 0, 0, 0};
  const double s = std::sin(angle / 2) / angle;
  return {std::cos(angle / 2), v[0] * s, v[1] * s, v[2] * s};
}

int stations_of(Config& cfg) {
  const int64_t n = cfg.integer("stations", 1, "", "receivers in use, 1..4");
  if (n < 1 || n > 4) cfg.fail("stations", "expected 1..4, got " + std::to_string(n));
  return static_cast<int>(n);
}

Rate slots_of(Config& cfg) {
  const int64_t hz =
      cfg.integer("update_Hz", 120, "Hz", "system update rate, shared round-robin by the stations");
  if (hz < 1) cfg.fail("update_Hz", "must be positive, got " + std::to_string(hz));
  return Rate::hz(hz);
}

}  // namespace

std::array<double, 3> euler_from_quat(const Quat& q) {
  const auto [w, x, y, z] = q;
  const double r00 = 1 - 2 * (y * y + z * z), r10 = 2 * (x * y + w * z);
  const double r20 = 2 * (x * z - w * y), r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y);
  return {std::atan2(r10, r00), std::asin(std::clamp(-r20, -1.0, 1.0)), std::atan2(r21, r22)};
}

TrackerSim::TrackerSim(Config& cfg)
    : Component(cfg),
      stations_(stations_of(cfg)),
      slots_(slots_of(cfg)),
      noise_m_(cfg.number("noise_m", 0.0008, "m", "position noise (σ) per axis")),
      noise_rad_(cfg.number("noise_rad", 0.0026, "rad", "orientation noise (σ) per axis")),
      range_m_(cfg.number("range_m", 0.76, "m", "motion box radius; beyond it error 'x'")),
      rng_(make_rng("noise")),
      last_slot_(stations_, -1),
      last_slot_next_(stations_, -1) {
  if (!(noise_m_ >= 0)) cfg.fail("noise_m", "must not be negative, got " + format_number(noise_m_));
  if (!(noise_rad_ >= 0))
    cfg.fail("noise_rad", "must not be negative, got " + format_number(noise_rad_));
  if (!(range_m_ > 0)) cfg.fail("range_m", "must be positive, got " + format_number(range_m_));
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
  m.q = quat_normalised(truth.q);
  if (noise_m_ > 0)
    for (double& c : m.p_m) c += noise_m_ * rng_.normal();
  if (noise_rad_ > 0) {
    std::array<double, 3> d{};
    for (double& c : d) c = noise_rad_ * rng_.normal();
    m.q = quat_normalised(quat_multiply(m.q, rotation(d)));
  }
  m.euler_rad = euler_from_quat(m.q);
  const auto& p = truth.p_m;
  m.error = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) > range_m_ ? 'x' : ' ';
  m.sample_time_ns = slot.ns;
  return m;
}

void TrackerSim::evaluate(Context& ctx) {
  const int64_t last = slots_.first_at_or_after(ctx.now() + Duration{1}) - 1;  // slot 0 is at 0
  for (int s = 0; s < stations_; ++s) {
    last_slot_next_[s] = last_slot_[s];
    if (last < s) continue;
    const int64_t mine = last - (last - s) % stations_;
    if (mine <= last_slot_[s]) continue;
    samples_[s]->set(measure(poses_[s]->get(), slots_.activation(mine)));
    last_slot_next_[s] = mine;
  }
  Health h;
  h.samples = static_cast<uint64_t>(last) + 1;
  h.age_ns = (ctx.now() - slots_.activation(last)).ns;
  health_->set(h);
}

void TrackerSim::update(Context&) {
  last_slot_ = last_slot_next_;
}

void TrackerSim::save(ByteWriter& w) const {
  for (const int64_t j : last_slot_) w.i64(j);
}

void TrackerSim::load(ByteReader& r) {
  for (int64_t& j : last_slot_) j = r.i64();
}

}  // namespace tactus::devices
