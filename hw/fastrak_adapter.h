// tracker.hw.fastrak — the Polhemus FASTRAK in the kernel (contract "tracker").
//
// Rate: the schedule's; the device itself updates at 120 Hz divided among the stations.
// Ports:
//   in  pose<s>     devices.Pose           unit ""  frame T  read only when port is 'emulator': the
//                                                            receivers' true poses the emulator
//                                                            measures, s = 1..stations
//   out station<s>  devices.TrackerSample  unit ""  frame T  the newest record of each station, in
//                                                            metres (inches and centimetres
//                                                            converted), with the quaternion, the
//                                                            Euler angles in rad and the error
//                                                            letter; sample_time_ns = arrival, wall
//                                                            clock since the start of the run (run
//                                                            time with port: emulator)
//   out health      devices.Health         unit ""  frame -  stale while a station waits for a
//                                                            record, fault past `timeout`
// timeout, on_timeout and on_disconnect: hw/policy.h.
// Parameters:
//   timeout        default 0.1 s           unit ""    range (0, inf)
//       time without a fresh sample before health is a fault (run time with port: emulator)
//   on_timeout     default "hold"          unit ""    range {hold, zero, stop}
//       past the timeout: hold (last sample), zero (zeros) or stop (end the run)
//   on_disconnect  default "stop"          unit ""    range {stop, hold, zero}
//       when the line hangs up
//   port           default "/dev/ttyUSB0"  unit ""    range -
//       serial device; 'emulator' starts the device's emulator on a pseudo-terminal
//   baud           default 9600            unit "Bd"  range -
//       line speed
//   emulator       default ""              unit ""    range -
//       the emulator the run starts and its faults, e.g. 'corrupt=0.01' (hw/emulator_host.h)
//   stations       default 1               unit ""    range [1, 4]
//       receivers to read (stations 1..N)
//   mode           default "poll"          unit ""    range {poll, continuous}
//       poll ('P' per activation) or continuous
//   wait           default true            unit ""    range -
//       poll mode: wait (up to timeout) for the polled records, as for the glove
//   format         default "binary"        unit ""    range {binary, ascii}
//       IEEE floats or text records
//   units          default "cm"            unit ""    range {cm, inches}
//       as the device reports
//   items          default [2, 4, 11, 1]   unit ""    range -
//       the output list: position, Euler angles, quaternion, CR LF; 18/19/20 ask for the 16-bit
//       items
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
