// What a hardware adapter does when its device goes quiet or away, and the line parameters
// every adapter shares.
//
// Parameters (read by read_line / read_policy, so every adapter spells them the same way):
//   port           the serial device (/dev/ttyUSB0), or "emulator": the run starts a byte-level
//                  emulator of the device on a pseudo-terminal and talks to it
//   baud           line speed
//   emulator       what the emulator the run starts emulates, and its faults (see
//                  hw/emulator_host.h), e.g. "sensors=22 corrupt=0.01 disconnect_at=2s"
//   timeout        how long without a fresh sample before health turns to fault, on the line's
//                  clock (LineLink::now_ns): the wall clock, or the run's time for an emulator
//                  the run started
//   on_timeout     hold | zero | stop: keep the last sample, deliver zeros, or end the run
//   on_disconnect  stop | hold | zero: the same choice when the line hangs up
// A run that stops ends with a RunError naming the device, the port and the fix; the trace
// and journals written so far are complete on disk (the executor closes them).
#pragma once

#include <string>

#include "components/devices/types.h"
#include "components/kernel/config.h"
#include "hw/emulator_host.h"
#include "hw/line_link.h"

namespace tactus::hw {

struct LineParams {
  std::string port;  // "emulator" for an emulator started by the run
  int baud;
  EmulatorSpec emulator;  // for the emulator
  bool emulated() const { return port == "emulator"; }
};
LineParams read_line(Config& cfg, int default_baud);

struct Policy {
  enum Action { kHold, kZero, kStop };
  Duration timeout;
  Action on_timeout, on_disconnect;
};
Policy read_policy(Config& cfg, Duration default_timeout);

// Tracks one adapter's sample stream and decides, each activation, what to deliver. Health
// is ok with a fresh sample, stale while the last one is held within the timeout, and fault
// past the timeout, when the device says it has no sample, or when the line is gone.
class Freshness {
 public:
  Freshness(std::string device, Policy p) : device_(std::move(device)), policy_(p) {}
  // Called every activation: `fresh` is whether a new sample arrived, `rx_ns` (the line's
  // clock) when the delivered sample arrived, `link` the line (closed or not), `refused` a reason
  // the device itself gave for having no sample (a fault at once), or nullptr. Returns whether the
  // outputs should be zeroed; throws RunError when the policy says stop.
  bool check(bool fresh, int64_t rx_ns, const LineLink& link, const char* refused = nullptr);
  devices::Health& health() { return health_; }
  int64_t timeout_ns() const { return policy_.timeout.ns; }

 private:
  std::string device_;
  Policy policy_;
  devices::Health health_;
  int64_t last_rx_ns_ = -1;
  int64_t start_ns_ = -1;
};

}  // namespace tactus::hw
