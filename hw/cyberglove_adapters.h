// The CyberGlove/CyberTouch adapters: the real glove and its actuators in the kernel.
//
// glove.hw.cyberglove (contract "glove")
//   in  hand_rad        f64[22]      rad  -  read only when port is 'emulator': the emulator
//                                             reads this hand, through the calibration
//   out raw_counts      u8[18|22]    -    -  the delivered record's sensor bytes
//   out angles_rad      f64[18|22]   rad  -  calibrated (the `calibration` file, or the default)
//   out status          GloveStatus  -    -  from the record's status byte; connected is false
//                                             while the unit answers "glove unplugged"
//   out sample_time_ns  i64          ns   -  when the record arrived: wall clock since the start
//   out health          Health       -    -  state, age, counters (corrupt records, resyncs)
// Rate: the schedule's. mode: poll (default) sends 'G' after each activation and, with
// `wait`, delivers at the next activation the record that poll brought (waiting for it at
// most `timeout`): every activation gets a new sample, one period old. mode: stream lets the
// unit stream at the activation period; each activation delivers the newest record.
// Every activation delivers exactly what it says, and `journal:` records it, so a hardware
// run replays without the hardware (glove.replay). Unlike simulated components the adapter
// takes its sample in evaluate(): the sample is the outside world's input to this instant.
//
// haptic.hw.cybertouch (contract "haptic")
//   in  amplitude     f64[6]  1  -  commanded amplitudes, sent as bytes round(255 a) with
//                                    'A' 0xFF a0..a5 whenever the bytes change (in emit())
//   out acknowledged  f64[6]  1  -  the last amplitudes the unit acknowledged ('A' NUL), /255
//   out health        Health  -  -  fault when a command stays unacknowledged past `timeout`
// It shares the glove's line: give both the same `port`.
#pragma once

#include <deque>
#include <memory>

#include "components/devices/calibration.h"
#include "hw/cyberglove_link.h"
#include "components/kernel/component.h"

namespace tactus::hw {

class GloveAdapter final : public Component {
 public:
  explicit GloveAdapter(Config& cfg);
  void initialize(Context& ctx) override;
  void evaluate(Context& ctx) override;
  void emit(Context& ctx) override;

 private:
  Input<devices::JointAngles> hand_rad_;
  Output<std::vector<uint8_t>> raw_counts_;
  Output<std::vector<double>> angles_rad_;
  Output<devices::GloveStatus> status_;
  Output<int64_t> sample_time_ns_;
  Output<devices::Health> health_;
  std::shared_ptr<CyberGloveLink> link_;
  bool polled_ = false;  // a record has been asked for (poll mode waits only then)
  void poll() {
    link_->poll();
    polled_ = true;
  }
  std::unique_ptr<devices::GloveCalibration> cal_;
  Freshness fresh_;
  bool stream_ = false, wait_ = true;
  int64_t start_ns_ = 0;
  GloveRecord rec_;
};

class TouchAdapter final : public Component {
 public:
  explicit TouchAdapter(Config& cfg);
  void initialize(Context& ctx) override;
  void evaluate(Context& ctx) override;
  void emit(Context& ctx) override;

 private:
  Input<devices::Amplitudes> amplitude_;
  Output<devices::Amplitudes> acknowledged_;
  Output<devices::Health> health_;
  std::shared_ptr<CyberGloveLink> link_;
  Freshness fresh_;
  std::optional<std::array<uint8_t, 6>> sent_;                      // the last amplitudes sent
  std::deque<std::pair<std::array<uint8_t, 6>, int64_t>> unacked_;  // sent, at (monotonic)
  uint64_t acks_seen_ = 0;
};

}  // namespace tactus::hw
