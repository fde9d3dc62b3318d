// The CyberGlove/CyberTouch adapters: the real glove and its actuators in the kernel.
//
// glove.hw.cyberglove — the real glove (contract "glove"). Rate: the schedule's.
// mode: poll (default) sends 'G' after each activation and, with `wait`, delivers at the next
// activation the record that poll brought (waiting for it at most `timeout`): every activation
// gets a new sample, one period old. mode: stream lets the unit stream at the activation period;
// each activation delivers the newest record. Every activation delivers exactly what it says, and
// `journal:` records it, so a hardware run replays without the hardware (glove.replay). Unlike
// simulated components the adapter takes its sample in evaluate(): the sample is the outside
// world's input to this instant.
// Ports:
//   in  hand_rad        f64[22]              unit "rad"  frame -
//       read only when port is 'emulator': the emulator reads this hand, through the calibration
//   out raw_counts      [u8]                 unit ""     frame -
//       the delivered record's sensor bytes (18 or 22)
//   out angles_rad      [f64]                unit "rad"  frame -
//       calibrated (the `calibration` file, or the default)
//   out status          devices.GloveStatus  unit ""     frame -
//       from the record's status byte; connected is false while the unit answers "glove unplugged"
//   out sample_time_ns  i64                  unit "ns"   frame -
//       when the record arrived: wall clock since the start (run time with port: emulator)
//   out health          devices.Health       unit ""     frame -
//       state, age, counters (corrupt records, resyncs)
// Parameters:
//   timeout        default 0.1 s           unit ""    range (0, inf)
//       time without a fresh sample before health is a fault (run time with port: emulator)
//   on_timeout     default "hold"          unit ""    range {hold, zero, stop}
//       past the timeout: hold (last sample), zero (zeros) or stop (end the run)
//   on_disconnect  default "stop"          unit ""    range {stop, hold, zero}
//       when the line hangs up
//   port           default "/dev/ttyUSB0"  unit ""    range -
//       serial device; 'emulator' starts the device's emulator on a pseudo-terminal
//   baud           default 115200          unit "Bd"  range -
//       line speed
//   emulator       default ""              unit ""    range -
//       the emulator the run starts and its faults, e.g. 'corrupt=0.01' (hw/emulator_host.h)
//   mode           default "poll"          unit ""    range {poll, stream}
//       poll ('G' per activation) or stream ('S')
//   wait           default true            unit ""    range -
//       poll mode: wait (up to timeout) for each polled record
//   reboot         default false           unit ""    range -
//       reboot the interface unit (^R) first
//   timestamps     default false           unit ""    range -
//       ask for the unit's time stamp (D 1)
//   period         default 0.01 s          unit ""    range (0, inf)
//       stream mode: the unit's sample period
//   calibration    default ""              unit ""    range -
//       calibration file (format: docs/devices.md); "": the default
//   hand           default "right"         unit ""    range {right, left}
//       used without a calibration
//
// haptic.hw.cybertouch — the CyberTouch's actuators (contract "haptic"). It shares the glove's
// line: give both the same `port`.
// Ports:
//   in  amplitude     f64[6]          unit "1"  frame -  commanded amplitudes, sent as bytes
//                                                        round(255 a) with 'A' 0xFF a0..a5 whenever
//                                                        the bytes change (in emit())
//   out acknowledged  f64[6]          unit "1"  frame -  the last amplitudes the unit acknowledged
//                                                        ('A' NUL), /255
//   out health        devices.Health  unit ""   frame -  fault when a command stays unacknowledged
//                                                        past `timeout`
// Parameters:
//   timeout        default 0.1 s           unit ""    range (0, inf)
//       time without a fresh sample before health is a fault (run time with port: emulator)
//   on_timeout     default "hold"          unit ""    range {hold, zero, stop}
//       past the timeout: hold (last sample), zero (zeros) or stop (end the run)
//   on_disconnect  default "stop"          unit ""    range {stop, hold, zero}
//       when the line hangs up
//   port           default "/dev/ttyUSB0"  unit ""    range -
//       serial device; 'emulator' starts the device's emulator on a pseudo-terminal
//   baud           default 115200          unit "Bd"  range -
//       line speed
//   emulator       default ""              unit ""    range -
//       the emulator the run starts and its faults, e.g. 'corrupt=0.01' (hw/emulator_host.h)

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
  std::deque<std::pair<std::array<uint8_t, 6>, int64_t>> unacked_;  // sent, at (link's clock)
  uint64_t acks_seen_ = 0;
};

}  // namespace tactus::hw
