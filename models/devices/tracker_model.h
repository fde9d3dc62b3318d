// tracker.sim — a simulated Polhemus FASTRAK (contract "tracker", devices/contracts.h).
//
// The device measures one station per update slot: slot j is at floor(j · 1e9 / update_Hz) ns
// (the integer lattice of Rate(update_Hz)) and measures station (j mod stations) + 1, so each
// station updates at update_Hz / stations. ASSUMPTION: this round-robin division; the FASTRAK
// manual gives 120 Hz for the system, and 120/N per station is the common reading
// (docs/devices.md, "Rates"). At an activation at t, a station whose latest slot j_s ≤ t is newer
// than its last sample takes a new one from its input as seen now, stamped with the slot's time;
// otherwise its output holds. Run the tracker at update_Hz (or a rate whose lattice contains the
// slots) for samples taken exactly at their slots. Until its first slot a station outputs the
// initial sample: origin, identity, sample_time_ns −1.
//
// A new sample of the true pose (p, q):
//   p_m       p + noise_m · N(0, 1) per axis
//   q         q/|q| ⊗ exp(δ/2), δ = noise_rad · N(0, 1) per axis (a small rotation about the
//             receiver's axes)
//   euler_rad (azimuth, elevation, roll) of q with R = Rz(az)·Ry(el)·Rx(roll) (kTrackerEuler)
//   error     'x' (out of the motion box) if |p| > range_m, else ' '; the sample is still
//             delivered, as the device does
//
// Feedthrough: station s from pose s only; health from none. State: each station's latest
// slot index.
// Ports:
//   in  pose<s>     devices.Pose           unit ""  frame T  station s's receiver, s = 1..stations
//                                                            (default: identity at kDefaultWrist_m,
//                                                            virtual_user.h)
//   out station<s>  devices.TrackerSample  unit ""  frame T  station s's latest sample
//   out health      devices.Health         unit ""  frame -  ok; samples = slots so far; age_ns =
//                                                            now − the latest slot
// Parameters:
//   stations   default 1       unit ""     range [1, 4]    receivers in use
//   update_Hz  default 120     unit "Hz"   range (0, inf)  system update rate, shared round-robin
//                                                          by the stations
//   noise_m    default 8e-04   unit "m"    range [0, inf)  position noise (σ) per axis
//   noise_rad  default 0.0026  unit "rad"  range [0, inf)  orientation noise (σ) per axis
//   range_m    default 0.76    unit "m"    range (0, inf)  motion box radius; beyond it error 'x'
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "components/devices/types.h"
#include "components/kernel/component.h"
#include "models/devices/virtual_user.h"

namespace tactus::devices {

class TrackerSim final : public Component {
 public:
  explicit TrackerSim(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  TrackerSample measure(const Pose& truth, Time slot);
  int stations_;
  Rate slots_;
  double noise_m_, noise_rad_, range_m_;
  Rng& rng_;
  std::vector<std::unique_ptr<Input<Pose>>> poses_;
  std::vector<std::unique_ptr<Output<TrackerSample>>> samples_;
  std::unique_ptr<Output<Health>> health_;
  State<std::vector<int64_t>> last_slot_;
};

}  // namespace tactus::devices
