// Runs a byte-level device emulator on a pseudo-terminal, with injectable faults.
//
// The emulators in models/devices/ are pure: bytes and a time in, bytes out. The host gives one
// a pty and a thread: it reads what the host program writes to the pty, hands it to the
// emulator with the current time, writes the replies and streamed records back, and applies
// the faults on the way out (device -> host), as a bad cable or a failing device would:
//
//   corrupt=P      each byte is replaced by a random byte with probability P
//   drop=P         each byte is lost with probability P
//   latency=D      every byte leaves D later (a duration: 5ms)
//   silent_at=T    from time T on, nothing is sent (the device hangs)
//   unplug_at=T    at time T the glove is unplugged from its interface unit (CyberGlove only)
//   disconnect_at=T  at time T the line hangs up: the pty closes, a host's read fails
//   seed=N         the seed of the fault draws (default 1)
// and what is emulated:
//   sensors=N      the CyberGlove's sensors, 18 (default) or 22
//   hand=right     the CyberGlove's hand, right (default) or left, as `?P` reports it
//   stations=N     the FASTRAK's receivers, 1 to 4 (default: the adapter's `stations`; 1 for
//                  `tactus emulate`)
// and the reply forms the sources disagree on (models/devices/emulator_variants.h):
//   reply=letter|echo|none unplugged=error|record extra=0|1|2 t_order=msb|lsb
//   olist=3char|2char|blanks
//
// written as `key=value` words separated by spaces or commas, e.g. "corrupt=0.01 silent_at=2s".
// Time is the emulator's clock: the wall clock since start for a standalone emulator
// (`tactus emulate`), or the run's simulated time when a run starts the emulator itself (the
// adapter feeds it every activation), so a fault at 2 s happens at 2 s of the schedule.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "hw/serial.h"
#include "components/kernel/time.h"
#include "models/devices/emulator_variants.h"

namespace tactus::hw {

struct EmulatorSpec {
  int sensors = 18;
  std::optional<int> stations;
  devices::EmulatorVariants variants;
  bool right_handed = true;
  double corrupt = 0, drop = 0;
  Duration latency{};
  std::optional<Time> silent_at, unplug_at, disconnect_at;
  uint64_t seed = 1;
};
// Parses the words above; throws std::invalid_argument naming the bad word and the syntax.
EmulatorSpec parse_emulator_spec(std::string_view spec);

// What the host needs of an emulator (both emulators provide these members).
struct ByteDevice {
  std::function<void(std::span<const uint8_t>, Time, std::vector<uint8_t>&)> receive;
  std::function<void(Time, std::vector<uint8_t>&)> advance;
  std::function<Time()> next_due;
  std::function<void(bool)> set_plugged;  // may be empty
};

template <class Emulator>
ByteDevice byte_device(Emulator& e) {
  ByteDevice d;
  d.receive = [&e](std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out) {
    e.receive(in, t, out);
  };
  d.advance = [&e](Time t, std::vector<uint8_t>& out) { e.advance(t, out); };
  d.next_due = [&e] { return e.next_due(); };
  if constexpr (requires { e.set_plugged(true); })
    d.set_plugged = [&e](bool p) { e.set_plugged(p); };
  return d;
}

class EmulatorHost {
 public:
  // Starts the thread. With `fed_clock`, time stands still until feed_time() moves it.
  EmulatorHost(ByteDevice dev, EmulatorSpec spec, bool fed_clock);
  ~EmulatorHost();
  EmulatorHost(const EmulatorHost&) = delete;
  EmulatorHost& operator=(const EmulatorHost&) = delete;

  // The pty a host program opens, e.g. /dev/pts/4.
  const std::string& path() const { return pty_.slave_path(); }
  // The run's time, for a fed clock (called by the adapter before it talks to the device).
  void feed_time(Time t) { fed_ns_.store(t.ns, std::memory_order_release); }
  bool hung_up() const { return hung_up_.load(); }
  uint64_t bytes_sent() const { return sent_.load(); }
  uint64_t bytes_corrupted() const { return corrupted_.load(); }
  uint64_t bytes_dropped() const { return dropped_.load(); }

 private:
  void loop();
  Time now() const;
  ByteDevice dev_;
  EmulatorSpec spec_;
  bool fed_clock_;
  int64_t start_ns_;
  Pty pty_;
  std::atomic<int64_t> fed_ns_{0};
  std::atomic<bool> stop_{false}, hung_up_{false};
  std::atomic<uint64_t> sent_{0}, corrupted_{0}, dropped_{0};
  std::thread thread_;
};

}  // namespace tactus::hw
