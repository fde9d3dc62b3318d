// One Polhemus FASTRAK on a serial line: the init sequence, polling or continuous output, and
// the reader thread that publishes each station's newest record without locks.
//
// Init sequence (after VRPN's and Vrui's; docs/devices.md, "What the adapters send"): `c` (stop
// continuous output), drop what was pending, `S` (the status record must come back: it proves a
// FASTRAK answers), `l<st>,1` and `O<st>,items` for stations 1..stations and `l<st>,0` for the
// others, `F`/`f` (ASCII/binary), `U`/`u` (inches/cm), `l1` (every configured station must be
// on: a station without a receiver stays off), `O<st>` (the readback must be the list sent, in
// any of the forms decode_output_list reads), then `C` for continuous output. Polling sends `P`
// (one record per active station).
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <vector>

#include "models/devices/fastrak_emulator.h"
#include "components/devices/fastrak_protocol.h"
#include "hw/latest.h"
#include "hw/line_link.h"
#include "hw/policy.h"

namespace tactus::hw {

struct TrackerRecord {
  devices::fastrak::Record record;
  int64_t rx_ns = 0;  // arrival time on the line's clock
};

class FastrakLink final : public LineLink {
 public:
  struct Setup {
    int stations = 1;
    devices::fastrak::Format format;
    bool continuous = false;
  };
  // Opens and initialises the tracker on `line.port` (or an emulator). Throws DeviceError.
  FastrakLink(const LineParams& line, const Setup& setup);
  ~FastrakLink() override;

  const devices::fastrak::Status& status() const { return status_; }
  // Synchronous phase: the `l1` readback, stations 1..4 on or off. Throws DeviceError.
  std::array<bool, 4> station_states();
  // Synchronous phase: switches every station on and reads back which are (those with a
  // receiver); for `tactus devices probe`.
  std::array<bool, 4> switch_on_all();
  void poll();  // 'P'
  bool take(int station, TrackerRecord& r) { return latest_[station - 1].take(r); }
  uint64_t corrupt() const { return corrupt_.load(); }
  uint64_t resyncs() const { return resyncs_.load(); }
  // An emulator started by the run measures these receiver poses from now on.
  void feed(const std::array<devices::Pose, 4>& poses_T);
  // Synchronous phase: sends `cmd` and waits for a reply to command letter `reply` (0: none,
  // just let the device settle for timeout_ns). Throws DeviceError on a timeout.
  devices::fastrak::Reply transact(std::string_view cmd, char reply, int64_t timeout_ns);

 private:
  void on_bytes(std::span<const uint8_t> bytes, int64_t rx_ns) override;
  Setup setup_;
  struct Emulated;           // an emulator and the poses it reads (owned by LineLink)
  Emulated* emu_ = nullptr;  // nullptr for real hardware
  devices::fastrak::Parser parser_;
  devices::fastrak::Status status_;
  std::array<Latest<TrackerRecord>, 4> latest_;
  std::vector<devices::fastrak::Record> records_;  // reader thread
  std::atomic<uint64_t> corrupt_{0}, resyncs_{0};
};

}  // namespace tactus::hw
