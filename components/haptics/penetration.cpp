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

devices::Amplitudes stretch_per_region(const devices::Amplitudes& stretch_m) {
  devices::Amplitudes d{};
  for (int r = 0; r < kRegions; ++r)
    if (stretch_m[r] > 0) d[r] = stretch_m[r];
  return d;
}

double PenetrationLaw::amplitude(double depth_m) const {
  if (!(depth_m > dead_zone_m)) return 0;
  const double a = gain_per_m * (depth_m - dead_zone_m);
  if (!(a > 0)) return 0;  // gain 0, also against an infinite depth (0 · ∞)
  return std::min(a, 1.0);
}

namespace {

PenetrationLaw law_of(Config& cfg) {
  PenetrationLaw law;
  law.gain_per_m = cfg.number(
      "gain_per_m", 200.0, "1/m",
      "amplitude per metre of penetration beyond dead_zone_m (200: full amplitude 5 mm past it)",
      at_least(0));
  law.dead_zone_m =
      cfg.number("dead_zone_m", 0.0, "m", "penetration below which an actuator stays off (0: none)",
                 at_least(0));
  const double saturation_m =
      cfg.number("saturation_depth_m", 0.0, "m",
                 "penetration at which the amplitude reaches 1, instead of gain_per_m (0: unused)",
                 at_least(0));
  if (saturation_m > 0) {
    if (cfg.has("gain_per_m"))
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
      stretch_(cfg.choice("source", {"contacts", "stretch"}, "contacts",
                          "the depth per region: the deepest contact (contacts) or the simulated "
                          "hand's stretch_m input (stretch)") == "stretch"),
      contacts_(this, {"contacts", "", "W", "contacts with their hand region and depth"}),
      stretch_m_(
          this, {"stretch_m", "m", "", "per region, the simulated hand's stretch (source stretch)"},
          devices::Amplitudes{}),
      amplitude_(this, {"amplitude", "1", "",
                        "commanded vibration per actuator, 0..1 (thumb, index, middle, ring, "
                        "little, palm)"}),
      depth_m_(this, {"depth_m", "m", "", "deepest penetration per hand region"}),
      active_(this,
              {"active", "", "", "bit r set while actuator r vibrates (1 thumb .. 32 palm)"}) {
  set_feedthrough(amplitude_, {&contacts_, &stretch_m_});
  set_feedthrough(depth_m_, {&contacts_, &stretch_m_});
  set_feedthrough(active_, {&contacts_, &stretch_m_});
}

void Penetration::evaluate(Context&) {
  const devices::Amplitudes d =
      stretch_ ? stretch_per_region(stretch_m_.get()) : deepest_per_region(contacts_.get());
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
  VibrationTally& t = tally_.next();
  ++t.activations;
  const devices::Amplitudes& a = amplitude_.value();
  for (int r = 0; r < kRegions; ++r) {
    t.vibrating[r] += a[r] > 0;
    t.peak[r] = std::max(t.peak[r], a[r]);
  }
}

std::vector<std::string> Penetration::report() const {
  const VibrationTally& t = tally_.get();
  std::string line;
  for (int r = 0; r < kRegions; ++r) {
    if (t.vibrating[r] == 0) continue;
    char part[64];
    const std::string_view name = devices::kActuatorNames[r];
    std::snprintf(part, sizeof part, "%s%.*s %.0f %% %.2f", line.empty() ? "" : ", ",
                  static_cast<int>(name.size()), name.data(),
                  100.0 * static_cast<double>(t.vibrating[r]) / static_cast<double>(t.activations),
                  t.peak[r]);
    line += part;
  }
  return {line.empty() ? "no actuator vibrated"
                       : "vibration (share of the activations, peak amplitude): " + line};
}

}  // namespace tactus::haptics
