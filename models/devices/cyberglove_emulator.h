// A byte-level CyberGlove / CyberTouch interface unit (CGIU): host bytes in, device bytes out,
// exactly as on the serial line (protocol: devices/cyberglove_protocol.h; facts: docs/devices.md,
// "Protocol facts the code relies on"). Pure: no threads, no clock, no randomness; time is
// injected and every output is a function of the inputs and their times. Whoever owns the pty
// calls receive() when host bytes arrive and advance() at next_due().
//
// Commands (binary upper case with raw parameters; ASCII lower case with decimal parameters
// and CR; input may be split anywhere across receive() calls):
//   G / g          one record ('G' binary, 'g ...' ASCII); unplugged: 'e' 'g' NUL
//   S / s          start streaming ('S' / 's' records) at the T period; unplugged: 'e' 'g'
//   T w1 w2        binary: each 16-bit MSB first (ASSUMPTION: the sources disagree on the
//                  order; two of the three drivers that send it intend MSB first; LSB first
//                  with Variant::period_lsb_first);
//   t w1 w2 CR     ASCII. Period = w1 * w2 / 115200 s, w1 >= 1. The period is never shorter
//                  than one binary record's transmission time at 115200 baud (10 bits per
//                  byte); so w2 = 0 ("as fast as possible") streams at that time.
//   N n            values per record: 1..sensors, else 'e' 'n'
//   M m0 m1 m2     software mask (LSB first); rejected ('e' 'n') when it enables no sensor
//   U D F L J W Q Y  and u d f l j w q y: one 0/1 parameter (else 'e' 'n'). F and Q are
//                  stored and reported only (values are not filtered or quantised); Y / y set
//                  binary / ASCII external sync, stored only (no sync input is modelled).
//   P b0 b1 b2     sets the writable flags (switch, light, sync, status, switch-controls-light,
//                  filter, time stamp, quantized); glove-in, right-handed, valid and CyberTouch
//                  are read only.
//   C A o.. g..    hardware offset and gain per glove sensor: C A + one offset per sensor
//   C O i o        (18 or 22) + one gain per sensor; C O sensor offset; C G sensor gain. Reply
//   C G i g        'C' letter NUL; bad index 'e' 'n'. ASSUMPTION: an output count is
//                  clamp((raw - offset) * gain / 128, 1, 255) in integers; power-up offset 0,
//                  gain 128 (identity). The sources name the command, not its arithmetic.
//   A n (i a)*n    CyberTouch set some / A 0xFF a0..a5 set all; reply 'A' NUL; an index > 5
//                  or n > 6 (but not 0xFF) is 'e' 'n' (parameters still consumed). Without the
//                  CyberTouch option: 'e' '?' after consuming the parameters.
//   B b            accepted, 'B' NUL, nothing changes (the line speed stays; ?B answers 0).
//   ? X            query: A (6 amplitudes), B, C (offsets then gains), D F J L Q U W Y (0/1),
//                  G (3 = initialised + glove connected, 1 unplugged), K (hardware mask), M, N,
//                  P, R (1 right), S (sensors), T (w1 w2 MSB first), V (Options::version),
//                  i (Options::info, answered at once); others 'e' '?'.
//   set commands   acknowledged with the letter as received (upper or lower case) then NUL;
//                  an ASCII one as Variant::ascii_ack says.
//   0x03, "^c"     stop streaming; no reply.
//   0x09, "^i"     re-initialise glove information: stops streaming; no reply, no change.
//   0x12, "^R"     reboot: stops streaming, discards input until Options::reboot_time later,
//                  then replies 0x12 CR LF NUL ('^' 'R' CR LF NUL after the two-character
//                  form) and returns to power-up state (boot time = that moment).
//   CR LF space    between commands: ignored. Any other byte: 'e' '?' NUL.
// ASSUMPTION: while streaming, 0x03 / ^c, 0x09 / ^i, 0x12 / ^R and complete 'A' commands are
// handled, the 'A' reply appended after the record in progress (never inside one); every other
// byte is discarded without reply, one at a time (so the parameter bytes of a discarded command
// are themselves read as commands: a 0x03 among them stops the stream). The sources do not say
// what a streaming CGIU does with input.
// Power-up: mask = hardware mask (kMask18 / kMask22), N = sensors, U = D = 0, filter on,
// switch controls light, light and switch off, T = 1152,1 (100 Hz), actuators 0.
// Records: values in ascending enabled-bit order of (M & hardware mask), the first N; glove
// sensor i is the i-th bit of the hardware mask and reads GloveReading::counts[i] (missing or
// 0 counts read as 1). The sample function is called once per record at its time. Status byte:
// plugged, switch, light (= switch when J=1, else the L state), 0x80. The wrist switch is the
// W state, overridden whenever the sampled wrist_switch changes. Time stamp counter: ticks of
// 1/115200 s since the last boot (power-up at t = 0), modulo 2^32. ASSUMPTION: that unit (the
// T period's clock); the sources do not give the counter's unit. Streamed records fall at
// t_S + k * period (k >= 1, from k, no drift) where t_S is when S arrived; while unplugged a
// due record is replaced by 'e' 'g' NUL (or, with Variant::unplugged_record, carries 'e' 'g').
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "components/devices/cyberglove_protocol.h"
#include "components/kernel/time.h"

namespace tactus::devices {

struct GloveReading {
  std::vector<uint8_t> counts;  // one per sensor the glove has (18 or 22), hardware order
  bool wrist_switch = false;
};

class CyberGloveEmulator {
 public:
  // Reply forms on which the sources differ (docs/devices.md, "Emulators"); the defaults are the
  // forms the emulator always had.
  struct Variant {
    enum class AsciiAck { kLetter, kEcho, kNone };
    // reply=: an ASCII set command is acknowledged with its letter and NUL, with the command as
    // received (its CR included) and NUL, or not at all.
    AsciiAck ascii_ack = AsciiAck::kLetter;
    // unplugged=record: while unplugged a binary record is sent whole (status bit 0 clear) with
    // 'e' 'g' before its NUL (VTi's and asr's form), instead of 'e' 'g' NUL alone.
    bool unplugged_record = false;
    // extra=N: N (0..2) unexplained bytes 0x01 after the status byte of every binary record
    // with the status byte on (the CyberGlove II observation).
    int extra_bytes = 0;
    // t_order=lsb: binary T parameters and the ?T reply least significant byte first.
    bool period_lsb_first = false;
  };
  struct Options {
    int sensors = 18;  // 18 or 22
    bool cybertouch = true;
    bool right_handed = true;
    Duration reboot_time{1'750'000'000};
    std::string info = "CyberGlove Interface Unit CGIU (tactus emulator)";  // no NUL
    std::array<uint8_t, 4> version = {2, 1, 1, 3};  // ?V: CGIU MSB LSB, glove MSB LSB; non-zero
    Variant variant{};
  };
  // Throws std::invalid_argument unless sensors is 18 or 22.
  CyberGloveEmulator(Options o, std::function<GloveReading(Time)> sample);

  // Host bytes arriving at t: first emits what is due at or before t, then handles the bytes.
  void receive(std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out);
  // Emits streamed records and the reboot reply due at or before t.
  void advance(Time t, std::vector<uint8_t>& out);
  // When advance() next has something to emit; kTimeMax if nothing.
  Time next_due() const;
  // Unplugged: ?G reports 1, status bit0 clear, G / S answer 'e' 'g' NUL.
  void set_plugged(bool plugged) { plugged_ = plugged; }

  std::array<uint8_t, 6> actuators() const { return s_.actuators; }
  bool streaming() const { return streaming_; }
  bool rebooting() const { return reboot_done_.has_value(); }
  uint32_t period_ticks() const;  // w1 * w2 in 1/115200 s, before the transmission-time floor
  cyberglove::RecordFormat format() const;
  cyberglove::ParamFlags flags() const;

 private:
  struct Settings {  // everything a reboot restores
    uint32_t mask = 0;
    int n = 0;
    bool status = false, timestamp = false, filter = true, light = false,
         switch_controls_light = true, wrist_switch = false, quantized = false, sync_binary = false,
         sync_ascii = false;
    uint16_t w1 = 1152, w2 = 1;
    std::vector<uint8_t> offsets, gains;
    std::array<uint8_t, 6> actuators{};
  };
  size_t command(std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out);
  size_t ascii_command(std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out);
  size_t actuator_command(std::span<const uint8_t> in, std::vector<uint8_t>& out);
  size_t calibration_command(std::span<const uint8_t> in, std::vector<uint8_t>& out);
  // `ascii`: the whole ASCII command (CR included), acknowledged as Variant::ascii_ack says;
  // empty for a binary command, acknowledged with its letter.
  void set_command(char letter, std::span<const uint32_t> args, std::vector<uint8_t>& out,
                   std::span<const uint8_t> ascii = {});
  void query_command(char letter, std::vector<uint8_t>& out) const;
  void start_stream(bool ascii, Time t, std::vector<uint8_t>& out);
  void record(uint8_t header, Time t, std::vector<uint8_t>& out);
  void reboot(Time t, bool two_char);
  void power_up(Time t);
  bool light() const { return s_.switch_controls_light ? s_.wrist_switch : s_.light; }
  uint32_t word(uint8_t first, uint8_t second) const;  // a binary T parameter
  uint32_t hardware_mask() const;

  Options o_;
  std::function<GloveReading(Time)> sample_;
  Settings s_;
  bool plugged_ = true;
  Time boot_{};
  std::vector<uint8_t> in_;  // host bytes not yet forming a complete command
  bool streaming_ = false, stream_ascii_ = false;
  Rate stream_rate_;  // activation k (k >= 1) is the k-th streamed record
  int64_t stream_k_ = 1;
  std::optional<Time> reboot_done_;
  bool reboot_two_char_ = false;
  std::optional<bool> last_sampled_switch_;
};

}  // namespace tactus::devices
