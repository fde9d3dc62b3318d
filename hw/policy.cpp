#include "hw/policy.h"

#include <stdexcept>

namespace tactus::hw {

namespace {

Policy::Action action(Config& cfg, std::string_view name, const char* def, std::string_view help) {
  const std::string a = cfg.choice(name, {"hold", "zero", "stop"}, def, help);
  return a == "hold" ? Policy::kHold : a == "zero" ? Policy::kZero : Policy::kStop;
}

}  // namespace

LineParams read_line(Config& cfg, int default_baud) {
  LineParams p;
  p.port = cfg.text("port", "/dev/ttyUSB0",
                    "serial device, e.g. /dev/ttyUSB0; 'emulator' starts the device's emulator "
                    "on a pseudo-terminal");
  if (p.port.empty()) cfg.fail("port", "expected a serial device path or 'emulator'");
  p.baud = static_cast<int>(cfg.integer("baud", default_baud, "Bd", "line speed"));
  const std::string spec =
      cfg.text("emulator", "", "the emulator the run starts and its faults, e.g. 'corrupt=0.01'");
  try {
    p.emulator = parse_emulator_spec(spec);
  } catch (const std::invalid_argument& e) {
    cfg.fail("emulator", e.what());
  }
  if (!spec.empty() && !p.emulated())
    cfg.fail("emulator", "applies only to an emulator; set `port: emulator`");
  return p;
}

Policy read_policy(Config& cfg, Duration default_timeout) {
  Policy p;
  p.timeout = cfg.duration(
      "timeout", default_timeout,
      "time without a fresh sample before health is a fault (run time with port: emulator)",
      above(0));
  p.on_timeout = action(cfg, "on_timeout", "hold",
                        "past the timeout: hold (last sample), zero (zeros) or stop (end the run)");
  p.on_disconnect = action(cfg, "on_disconnect", "stop",
                           "when the line hangs up: stop (end the run), hold or zero");
  return p;
}

bool Freshness::check(bool fresh, int64_t rx_ns, const LineLink& link, const char* refused) {
  const int64_t now = link.now_ns();
  if (start_ns_ < 0) start_ns_ = now;
  if (fresh) {
    last_rx_ns_ = rx_ns;
    ++health_.samples;
  }
  const int64_t since = now - (last_rx_ns_ >= 0 ? last_rx_ns_ : start_ns_);
  health_.age_ns = last_rx_ns_ >= 0 ? now - last_rx_ns_ : 0;
  if (link.closed()) {
    health_.state = devices::Health::kFault;
    if (policy_.on_disconnect == Policy::kStop)
      throw RunError(device_ + ": " + link.closed_reason() +
                     "; reconnect the device and run again, or set on_disconnect: hold");
    return policy_.on_disconnect == Policy::kZero;
  }
  if (!fresh && (since > policy_.timeout.ns || refused)) {
    ++health_.timeouts;
    health_.state = devices::Health::kFault;
    if (policy_.on_timeout == Policy::kStop)
      throw RunError(device_ + ": " +
                     (refused ? std::string(refused)
                              : "no sample for " + format_duration(Duration{since}) + " (timeout " +
                                    format_duration(policy_.timeout) +
                                    "); check power, cable and baud rate") +
                     ", or set on_timeout: hold");
    return policy_.on_timeout == Policy::kZero;
  }
  health_.state = fresh ? devices::Health::kOk : devices::Health::kStale;
  return false;
}

}  // namespace tactus::hw
