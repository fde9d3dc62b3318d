// tracker.hw.fastrak — the Polhemus FASTRAK in the kernel (contract "tracker").
//
//   in  pose1..poseN        Pose           m  T  read only when port is 'emulator': the
//                                                 receivers' true poses the emulator measures
//   out station1..stationN  TrackerSample  m  T  the newest record of each station, in metres
//                                                 (inches and centimetres converted), with the
//                                                 quaternion, the Euler angles in rad and the
//                                                 error letter; sample_time_ns = arrival, wall
//                                                 clock since the start of the run
//   out health              Health         -  -  stale while a station waits for a record,
//                                                 fault past `timeout`
// Parameters: port, baud, emulator, timeout, on_timeout, on_disconnect (hw/policy.h);
// stations (1..4); mode poll | continuous; format binary | ascii; units cm | inches; items
// (the output list, default 2,4,11,1: position, Euler angles, quaternion, CR LF; 18/19/20 ask
// for the 16-bit items); wait (poll mode: wait for the polled records, as for the glove).
// Rate: the schedule's; the device itself updates at 120 Hz divided among the stations.
#pragma once

#include <memory>
#include <vector>

#include "hw/fastrak_link.h"
#include "components/kernel/component.h"

namespace tactus::hw {

class FastrakAdapter final : public Component {
 public:
  explicit FastrakAdapter(Config& cfg);
  void initialize(Context& ctx) override;
  void evaluate(Context& ctx) override;
  void emit(Context& ctx) override;

 private:
  std::vector<std::unique_ptr<Input<devices::Pose>>> poses_;
  std::vector<std::unique_ptr<Output<devices::TrackerSample>>> stations_;
  Output<devices::Health> health_;
  std::unique_ptr<FastrakLink> link_;
  bool polled_ = false;  // a record has been asked for (poll mode waits only then)
  void poll() {
    link_->poll();
    polled_ = true;
  }
  Freshness fresh_;
  bool continuous_ = false, wait_ = true, centimetres_ = false;
  int64_t start_ns_ = 0;
};

}  // namespace tactus::hw
