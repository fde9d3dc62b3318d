// A byte-level Polhemus FASTRAK: host command bytes in, the bytes the device would send out.
//
// Pure engine: no threads, no clock, no randomness. The caller (the pty host) injects time:
// receive() hands it host bytes that arrived at t, advance() asks for the continuous-mode records
// due at or before t, next_due() says when the next one is. The true pose of each receiver comes
// from the `sample` callback (metres, transmitter frame T), called with the time the record is
// sampled; the engine converts it to the configured units and encoding (fastrak_protocol.h).
//
// Behaviour (commands: docs/devices.md, "FASTRAK commands and replies"; "stored" means
// accepted, validated and kept, not applied to the output):
//  * Factory defaults: ASCII, inches, list 2,4,1 on every station, polled, stations 1..stations
//    active, compensation off, filters 0.2,0.2,0.8,0.8, hemisphere +X.
//  * Single-byte commands, acted on when the byte arrives: P (one record per active station,
//    sampled at t), C/c, F/f, U/u, D/d, S (55-byte status, station '1'), T (a "21T..." text
//    line), W (factory defaults), ^K (save the configuration), ^Y (re-initialise: restore the
//    saved configuration, which is factory until ^K; input is ignored and nothing is sent for
//    Options::reinit_delay), ^Q/^S (resume/suspend output; while suspended, replies are held and
//    sent on ^Q, continuous records are dropped). ^Q/^S/^Y/^K act even inside a command line.
//  * y<digit>: sync mode 0..2 (two bytes, no CR needed).
//  * CR-terminated commands, complete at CR (bytes may arrive in any split): O<st>,items (set;
//    O<st> reads back "2<st>O" + the items in Options::olist's form), l<st>,0/1 (set; l<st> reads
//    back 9 bytes; turning on a station without a receiver is ignored), and, stored: H<st>,x,y,z;
//    A<st>,9 numbers; R<st>; B<st>; b<st>; G az,el,rl; r az,el,rl; N<st>,x,y,z; e<st>,mode; x/v 4
//    numbers in 0..1; I<st>,dist; Q<st>,... and V<st>,... (numbers); o<rate code>,... (24..1152, no
//    speed change); X<text> sets the configuration ID (16 chars), X alone reads it back ("21X<id>"
//    CR LF).
//  * Errors: an unknown command letter -> error record code -99 (the letter alone; other bytes
//    outside a command - digits, punctuation, CR, LF, blanks - are ignored); a missing field -1,
//    a non-numeric field -2, a value out of range -3, a line longer than 255 bytes -5.
//  * Continuous mode: the device has a frame every update_period (frame k at k * update_period
//    from power-on). divide_rate: one record per frame, round robin over the active stations
//    (per-station rate 120/N Hz); otherwise every frame carries one record per active station.
//    ASSUMPTION: round robin (the default); the sources give 120 Hz for the system, not how the
//    stations share it (docs/devices.md, "Rates"). The first frame after C is the first one
//    strictly after the C. Records are emitted at frame time whatever the baud rate (pacing is
//    the pty host's business).
//  * Item 3 (relative position) is the change since the station's previous record; item 16 is
//    TrackerReading::stylus. Hemisphere, alignment, boresight, increment, envelopes, filters and
//    tip offsets are stored but not applied.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "components/devices/fastrak_protocol.h"
#include "components/devices/types.h"
#include "components/kernel/time.h"

namespace tactus::devices {

// One station's truth at a sampling instant.
struct TrackerReading {
  Pose pose_T;          // receiver pose in T, metres
  uint8_t error = ' ';  // the error byte to report: ' ' or a letter
  bool stylus = false;  // stylus switch (item 16)
};

class FastrakEmulator {
 public:
  struct Options {
    int stations = 1;  // receivers present, 1..4
    Duration update_period{1'000'000'000 / 120};
    bool divide_rate = true;
    Duration reinit_delay = Duration::seconds(5);       // ^Y; every known host waits 10 s or more
    std::string firmware = "3.00";                      // 6 chars in the status record
    std::string system_id = "FASTRAK tactus emulator";  // 32 chars in the status record
    // olist=: how O<st> reads the list back (3-character fields unless told otherwise).
    fastrak::OutputListForm olist = fastrak::OutputListForm::kThreeChar;
  };
  using Sample = std::function<TrackerReading(int station, Time t)>;

  // Throws std::invalid_argument if stations is not 1..4 or update_period is not positive.
  FastrakEmulator(Options o, Sample sample);

  // Host bytes that arrived at t (t never decreases; an earlier t is taken as the latest seen).
  // First emits the continuous records due at or before t, then the replies, appended to `out`.
  void receive(std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out);
  // Appends the continuous-mode records due at or before t.
  void advance(Time t, std::vector<uint8_t>& out);
  // Time of the next continuous record, kTimeMax if none is pending (polled or suspended).
  Time next_due() const;

  bool continuous() const { return cfg_.continuous; }
  bool binary() const { return cfg_.binary; }
  bool centimetres() const { return cfg_.centimetres; }
  bool compensation() const { return cfg_.compensation; }
  bool suspended() const { return suspended_; }
  Time busy_until() const { return busy_until_; }
  bool active(int station) const;             // station 1..4
  fastrak::Format format(int station) const;  // the station's current record format
  std::array<double, 3> hemisphere(int station) const;
  bool boresight(int station) const;
  const std::array<double, 4>& position_filter() const { return cfg_.position_filter; }
  const std::array<double, 4>& attitude_filter() const { return cfg_.attitude_filter; }
  int sync_mode() const { return cfg_.sync_mode; }
  int baud_code() const { return cfg_.baud_code; }
  const std::string& config_id() const { return cfg_.config_id; }
  uint64_t error_records() const { return error_records_; }  // command error records sent

 private:
  struct StationConfig {
    std::vector<int> items{fastrak::kPosition, fastrak::kEuler, fastrak::kCrLf};
    bool active = false;
    std::array<double, 3> hemisphere{1, 0, 0};
    std::array<double, 9> alignment{0, 0, 0, 1, 0, 0, 0, 1, 0};
    bool boresight = false;
    std::array<double, 3> tip{};
    int button_mode = 0;
    double increment = 0;
  };
  struct Config {
    bool binary = false, centimetres = false, continuous = false, compensation = false;
    std::array<StationConfig, fastrak::kMaxStations> stations{};
    std::array<double, 4> position_filter{0.2, 0.2, 0.8, 0.8};
    std::array<double, 4> attitude_filter{0.2, 0.2, 0.8, 0.8};
    std::array<double, 3> boresight_ref{}, mount{};
    int sync_mode = 0;
    int baud_code = 96;
    std::string config_id;
  };

  Config factory() const;
  Time frame_time(int64_t k) const { return Time{k * opt_.update_period.ns}; }
  void emit(std::string_view bytes, std::vector<uint8_t>& out);
  void emit_record(int station, Time t, std::vector<uint8_t>& out);
  void command_byte(uint8_t b, Time t, std::vector<uint8_t>& out);
  void single(char c, Time t, std::vector<uint8_t>& out);
  void line(std::string_view text, std::vector<uint8_t>& out);
  void error(std::string_view command, int code, int position, int field, int station,
             std::vector<uint8_t>& out);

  Options opt_;
  Sample sample_;
  Config cfg_, saved_;
  Time now_{};
  Time busy_until_{};
  bool suspended_ = false;
  std::string held_;           // replies held while suspended
  std::string line_;           // the CR-terminated command being received
  bool in_line_ = false;       // line_ holds a command letter
  bool discarding_ = false;    // an over-long line: skip to its CR
  bool sync_pending_ = false;  // 'y' received, the mode byte is next
  int64_t next_frame_ = 0;
  int last_station_ = 0;  // station of the previous continuous record (round robin)
  std::array<std::array<double, 3>, fastrak::kMaxStations> last_position_{};
  std::array<bool, fastrak::kMaxStations> has_last_position_{};
  uint64_t error_records_ = 0;
};

}  // namespace tactus::devices
