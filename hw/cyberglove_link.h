// One CyberGlove/CyberTouch interface unit on a serial line: the init sequence, sampling,
// the actuators, and the reader thread.
//
// The glove's sensors and the CyberTouch's actuators share one line, so the glove adapter
// and the actuator adapter of a run share one link per port (open() hands out the same link
// for the same port). Until start() the link talks synchronously (the init sequence, `tactus
// devices probe`); from start() on a reader thread parses everything that arrives, publishes
// the newest record without locks (Latest) and counts actuator acknowledgements; the kernel
// thread only writes commands (a 'G' poll, an 'A' amplitude set).
//
// Init sequence (Immersion's and ViSTA's; docs/devices.md, "What the adapters send"): optional
// reboot (^R, wait for its reply), ^C to stop a stream left running, `?G` (the glove must be
// plugged in), `?S` sensor count, `?P` parameter flags (the CyberTouch bit, the hand), `?K`
// hardware mask, then `M` with that mask and `N` with the sensor count, `U 1` (a status byte in
// every record: the wrist switch), `D` (time stamps, optional). Streaming adds the period
// (ASCII `t w1 w2`, the byte order of binary `T` is uncertain), checked with `?T` in either byte
// order because units acknowledge `t` in different forms or not at all, and `S`; it is stopped
// with ^C on close. A record that carries 'e' 'g' (VTi's and asr's "glove unplugged") is not a
// sample: it sets unplugged(), like an 'e' 'g' reply alone.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "models/devices/cyberglove_emulator.h"
#include "components/devices/cyberglove_protocol.h"
#include "hw/latest.h"
#include "hw/line_link.h"
#include "hw/policy.h"

namespace tactus::hw {

struct GloveInfo {
  int sensors = 0;
  devices::cyberglove::ParamFlags flags;  // cybertouch, right_handed, ...
  uint32_t hardware_mask = 0;
  devices::GloveStatus status;
  std::string text;              // ?i
  std::vector<uint8_t> version;  // ?V
};

// A record as the reader thread received it.
struct GloveRecord {
  devices::cyberglove::Record record;
  int64_t rx_ns = 0;  // arrival time on the line's clock
};

class CyberGloveLink final : public LineLink {
 public:
  // The link for `line.port`, opened and initialised on first use. Throws DeviceError.
  static std::shared_ptr<CyberGloveLink> open(const LineParams& line, bool reboot);
  ~CyberGloveLink() override;

  const GloveInfo& info() const { return info_; }
  // Before start(): what records contain (the status byte is always on) and whether the unit
  // streams at `period_ns` or answers polls.
  void configure(bool timestamp, bool stream, int64_t period_ns);

  // Kernel thread, from start() on.
  void poll();                                          // asks for one record ('G')
  void set_actuators(const std::array<uint8_t, 6>& a);  // 'A' 0xFF a0..a5
  bool take(GloveRecord& r) { return latest_.take(r); }
  uint64_t acks() const { return acks_.load(); }  // 'A' acknowledgements received
  uint64_t corrupt() const { return corrupt_.load(); }
  uint64_t resyncs() const { return resyncs_.load(); }
  bool unplugged() const { return unplugged_.load(); }  // the unit answered 'e' 'g'

  // An emulator started by the run reads this hand (as counts) from now on.
  void feed(const std::vector<uint8_t>& counts);

  // Synchronous request/response, before start(): sends `cmd`, returns the first frame (with
  // `query`, the reply is announced to the parser and acknowledgements before it are skipped).
  // Throws DeviceError after timeout_ns: "no reply" when nothing came, otherwise naming the
  // bytes that were not understood.
  devices::cyberglove::Frame transact(const std::vector<uint8_t>& cmd, char query = 0,
                                      int64_t timeout_ns = 1'000'000'000);

 private:
  CyberGloveLink(const LineParams& line, bool reboot);
  void init(bool reboot);
  void on_bytes(std::span<const uint8_t> bytes, int64_t rx_ns) override;
  std::string key_;  // the `port` parameter that opened it
  struct Emulated;           // an emulator and the hand it reads (owned by LineLink)
  Emulated* emu_ = nullptr;  // nullptr for real hardware
  devices::cyberglove::Parser parser_;
  GloveInfo info_;
  bool streaming_ = false;
  Latest<GloveRecord> latest_;
  std::vector<devices::cyberglove::Frame> frames_;  // reader thread
  std::atomic<uint64_t> acks_{0}, corrupt_{0}, resyncs_{0};
  std::atomic<bool> unplugged_{false};
};

}  // namespace tactus::hw
