#include "components/haptics/penetration.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "components/kernel/value.h"

namespace tactus::haptics {

devices::Amplitudes deepest_per_region(const physics::ContactList& contacts) {
  devices::Amplitudes d{};
  for (const physics::Contact& c : contacts.contacts) {
    if (c.region < 0 || c.region >= kRegions) continue;
    // A negative depth never beats the initial 0, and a NaN compares false: both ignored.
    if (c.depth_m > d[c.region]) d[c.region] = c.depth_m;
  }
  return d;
}

double PenetrationLaw::amplitude(double depth_m) const {
  if (!(depth_m > dead_zone_m)) return 0;
  const double a = gain_per_m * (depth_m - dead_zone_m);
  if (!(a > 0)) return 0;  // gain 0, also against an infinite depth (0 · ∞)
  return std::min(a, 1.0);
}

namespace {

// True if the schedule gives parameter `name`: Config::where returns the place of its value
// then, and otherwise the place of the instance's params (the same as for a name that no
// schedule can give).
bool given(const Config& cfg, std::string_view name) {
  const SourceLoc here = cfg.where(name), none = cfg.where("");
  return here.line != none.line || here.column != none.column;
}

PenetrationLaw law_of(Config& cfg) {
  PenetrationLaw law;
  law.gain_per_m = cfg.number(
      "gain_per_m", 200.0, "1/m",
      "amplitude per metre of penetration beyond dead_zone_m (200: full amplitude 5 mm past it)");
  law.dead_zone_m = cfg.number("dead_zone_m", 0.0, "m",
                               "penetration below which an actuator stays off (0: none)");
  const double saturation_m =
      cfg.number("saturation_depth_m", 0.0, "m",
                 "penetration at which the amplitude reaches 1, instead of gain_per_m (0: unused)");
  if (!(law.gain_per_m >= 0))
    cfg.fail("gain_per_m", "must not be negative, got " + format_number(law.gain_per_m) +
                               "; it is the amplitude per metre of penetration beyond "
                               "dead_zone_m (e.g. 200: full amplitude 5 mm past it)");
  if (!(law.dead_zone_m >= 0))
    cfg.fail("dead_zone_m", "must not be negative, got " + format_number(law.dead_zone_m) +
                                "; it is the penetration in metres below which an actuator "
                                "stays off (0: none)");
  if (!(saturation_m >= 0))
    cfg.fail("saturation_depth_m",
             "must not be negative, got " + format_number(saturation_m) +
                 "; give the penetration in metres at which the amplitude reaches 1, or leave "
                 "it out to use gain_per_m");
  if (saturation_m > 0) {
    if (given(cfg, "gain_per_m"))
      cfg.fail("saturation_depth_m",
               "give gain_per_m or saturation_depth_m, not both; saturation_depth_m sets the "
               "gain to 1 / (saturation_depth_m - dead_zone_m)");
    if (!(saturation_m > law.dead_zone_m))
      cfg.fail("saturation_depth_m",
               "must be greater than dead_zone_m (" + format_number(law.dead_zone_m) + "), got " +
                   format_number(saturation_m) +
                   "; the amplitude rises from 0 at dead_zone_m to 1 at saturation_depth_m");
    law.gain_per_m = 1.0 / (saturation_m - law.dead_zone_m);
  }
  return law;
}

}  // namespace

Penetration::Penetration(Config& cfg)
    : Component(cfg),
      law_(law_of(cfg)),
      contacts_(this, {"contacts", "", "W", "contacts with their hand region and depth"}),
      amplitude_(this, {"amplitude", "1", "",
                        "commanded vibration per actuator, 0..1 (thumb, index, middle, ring, "
                        "little, palm)"}),
      depth_m_(this, {"depth_m", "m", "", "deepest penetration per hand region"}),
      active_(this,
              {"active", "", "", "bit r set while actuator r vibrates (1 thumb .. 32 palm)"}) {
  set_feedthrough(amplitude_, {&contacts_});
  set_feedthrough(depth_m_, {&contacts_});
  set_feedthrough(active_, {&contacts_});
}

void Penetration::evaluate(Context&) {
  const devices::Amplitudes d = deepest_per_region(contacts_.get());
  devices::Amplitudes& a = amplitude_.value();
  int32_t active = 0;
  for (int r = 0; r < kRegions; ++r) {
    a[r] = law_.amplitude(d[r]);
    if (a[r] > 0) active |= 1 << r;
  }
  depth_m_.set(d);
  active_.set(active);
}

void Penetration::update(Context&) {
  ++activations_;
  const devices::Amplitudes& a = amplitude_.value();
  for (int r = 0; r < kRegions; ++r) {
    vibrating_[r] += a[r] > 0;
    peak_[r] = std::max(peak_[r], a[r]);
  }
}

void Penetration::save(ByteWriter& w) const {
  w.i64(activations_);
  for (int r = 0; r < kRegions; ++r) {
    w.i64(vibrating_[r]);
    w.f64(peak_[r]);
  }
}

void Penetration::load(ByteReader& r) {
  activations_ = r.i64();
  for (int k = 0; k < kRegions; ++k) {
    vibrating_[k] = r.i64();
    peak_[k] = r.f64();
  }
}

std::vector<std::string> Penetration::report() const {
  std::string line;
  for (int r = 0; r < kRegions; ++r) {
    if (vibrating_[r] == 0) continue;
    char part[64];
    const std::string_view name = devices::kActuatorNames[r];
    std::snprintf(part, sizeof part, "%s%.*s %.0f %% %.2f", line.empty() ? "" : ", ",
                  static_cast<int>(name.size()), name.data(),
                  100.0 * static_cast<double>(vibrating_[r]) / static_cast<double>(activations_),
                  peak_[r]);
    line += part;
  }
  return {line.empty() ? "no actuator vibrated"
                       : "vibration (share of the activations, peak amplitude): " + line};
}

}  // namespace tactus::haptics
