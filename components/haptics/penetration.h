// haptics.penetration — vibrotactile output from contact penetration: each of the CyberTouch's
// six actuators vibrates in proportion to how deep its hand region is pushed into something.
//
// Per region r (0 thumb, 1 index, 2 middle, 3 ring, 4 little, 5 palm; physics::kRegions, the
// same order as devices::kActuatorNames):
//
//   d_r = max(0, max { c.depth_m : c in contacts, c.region == r })   (0 without such contacts)
//                                                                     (source contacts)
//   d_r = max(0, stretch_m[r])                                        (source stretch)
//   a_r = min(1, gain · (d_r − dead_zone_m))   if d_r > dead_zone_m
//   a_r = 0                                    otherwise
//
// with gain = gain_per_m, or gain = 1 / (saturation_depth_m − dead_zone_m) when
// saturation_depth_m is given. Contacts whose region is not 0..5 (−1: no hand body involved)
// are ignored; a negative depth counts as 0; a depth that is not a number is ignored. Note that
// physics.ode reports a hand body's contacts with static and kinematic geometry too (without
// pushing anything), so a hand is felt against every object but its own other proxies.
// With `source: stretch` the depth is the simulated hand's spring stretch per region (physics.ode's
// `<hand>_stretch_m` with `hand_mode: simulated`, docs/scenes.md): how far the tracked hand is
// pushed into what the simulated one touches, 0 while that region touches nothing; the
// contacts are then not read (but stay connected, so the wiring is the same in both sources).
//
// Rate: from the schedule — the physics rate (the contacts change only there, typically
// 200 Hz) or the haptic device's (typically 1 kHz; between physics steps it reads the held
// contacts and repeats its output). Feedthrough: every output from `contacts`, so a direct
// connection from physics.ode (which has none) never closes a loop.
// Ports:
//   in  contacts   physics.ContactList  unit ""   frame W  the contact solver's contacts (depths in
//                                                          m)
//   in  stretch_m  f64[6]               unit "m"  frame -  per region, the simulated hand's
//                                                          stretch (source stretch); default zeros
//   out amplitude  f64[6]               unit "1"  frame -  a_r, 0..1 in kActuatorNames order
//                                                          (Amplitudes): the haptic contract's
//                                                          input
//   out depth_m    f64[6]               unit "m"  frame -  d_r, the deepest penetration per region
//                                                          (for traces, expectations)
//   out active     i32                  unit ""   frame -  bit r set while a_r > 0 (1 thumb, 2
//                                                          index, 4 middle, 8 ring, 16 little, 32
//                                                          palm): which actuators vibrate, for
//                                                          expectations
// Parameters:
//   gain_per_m          default 200  unit "1/m"  range [0, inf)
//       amplitude per metre of penetration beyond the dead zone; 200 gives full amplitude 5 mm past
//       it, the scale of a fingertip pad's compression in a firm grasp (no source gives a gain;
//       tune it to the hand model's penetrations, or set saturation_depth_m)
//   dead_zone_m         default 0    unit "m"    range [0, inf)
//       depth below which an actuator stays off (0: every contact that penetrates at all is felt)
//   saturation_depth_m  default 0    unit "m"    range [0, inf)
//       (0: unused) if positive, the depth at which the amplitude reaches 1; the gain is then 1 /
//       (saturation_depth_m − dead_zone_m). Giving both gain_per_m and saturation_depth_m is an
//       error.
//   source              default "contacts"  unit ""  range {contacts, stretch}
//       what d_r is: the deepest contact penetration of region r, or stretch_m[r]
// Checked: gain_per_m ≥ 0, dead_zone_m ≥ 0, saturation_depth_m ≥ 0 and, if positive, greater
// than dead_zone_m. The outputs are a pure function of the input; the state is only a tally
// for report() (per actuator, the activations it vibrated in and its peak amplitude), saved in
// checkpoints.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "components/devices/types.h"
#include "components/kernel/component.h"
#include "components/physics/types.h"

namespace tactus::haptics {

inline constexpr int kRegions = static_cast<int>(physics::kRegions.size());
static_assert(kRegions == devices::kActuators, "one actuator per hand region");

// d_r of every region: the deepest penetration of its contacts, 0 where it has none.
devices::Amplitudes deepest_per_region(const physics::ContactList& contacts);

// What report() tells: per actuator, the activations it vibrated in and its peak amplitude.
struct VibrationTally {
  static constexpr std::string_view type_name = "tactus.haptics.VibrationTally";
  int64_t activations = 0;
  std::array<int64_t, devices::kActuators> vibrating{};
  devices::Amplitudes peak{};
  template <class V>
  void visit(V& v) {
    v("activations", activations);
    v("vibrating", vibrating);
    v("peak", peak);
  }
};

// The amplitude law a(d) of one actuator.
struct PenetrationLaw {
  double gain_per_m = 200;
  double dead_zone_m = 0;
  double amplitude(double depth_m) const;
};

// d_r from the stretch: max(0, stretch_m[r]), a NaN counting as 0 (as a NaN depth does).
devices::Amplitudes stretch_per_region(const devices::Amplitudes& stretch_m);

class Penetration final : public Component {
 public:
  explicit Penetration(Config& cfg);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;
  // Which actuators vibrated, for what share of the activations, and their peak amplitude.
  std::vector<std::string> report() const override;
  const PenetrationLaw& law() const { return law_; }

 private:
  PenetrationLaw law_;
  bool stretch_;  // source: stretch
  Input<physics::ContactList> contacts_;
  Input<devices::Amplitudes> stretch_m_;
  Output<devices::Amplitudes> amplitude_;
  Output<devices::Amplitudes> depth_m_;
  Output<int32_t> active_;
  State<VibrationTally> tally_{this, "tally",
                               "activations, and per actuator those it vibrated in "
                               "and its peak amplitude (for report())"};
};

}  // namespace tactus::haptics
