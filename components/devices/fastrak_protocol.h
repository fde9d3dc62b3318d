// The Polhemus FASTRAK serial protocol: data records, 16-bit items, host commands, replies, and
// a resynchronising host-side stream parser. Shared by the real adapter (hw/) and the byte-level
// emulator (models/devices/fastrak_emulator.h). Pure codec: no I/O, no clocks, no allocation
// beyond the vectors and strings it returns. Spec: docs brief "device-protocols.md" section 2.
//
// Units and frames. Everything in a Record is in the device's units: position in inches (factory
// default) or centimetres (after `u`), angles in degrees, quaternion and direction cosines
// dimensionless. All of them are in the transmitter frame T (+X forward, away from the cable, +Z
// down). The attitude R maps receiver axes into T: R = Rz(az) * Ry(el) * Rx(roll), azimuth about
// Z, elevation about Y, roll about X. The quaternion is (w, x, y, z), scalar first on the wire.
// Direction cosines: item 5/6/7 is the receiver's X/Y/Z axis expressed in T, i.e. column 0/1/2
// of R (the manual tabulates them as rows of the attitude matrix R^T: X = cA cE, sA cE, -sE).
//
// Record layout (type '0'): '0', station '1'..'4', error byte (' ' or a letter), then the
// station's output-list items in order. Item sizes (bytes):
//
//   item                     ASCII        binary (`f`)
//   0 / 50 space             1 ' '        1 ' '
//   1 / 51 CR LF             2            2
//   2, 3, 4 (pos, rel, eul)  3 x 7        3 x float32
//   5, 6, 7 (cosine rows)    3 x 7        3 x float32
//   11 quaternion            4 x 7        4 x float32
//   16 / 66 stylus           2 (' ', '0'/'1')  2 (same two characters; an assumption)
//   18 pos16, 19 euler16     3 x 2        3 x 2
//   20 quat16                4 x 2        4 x 2
//   52-57 extended           3 x 13       as 2-7 (float32 is already full precision; assumption)
//   61 extended quaternion   4 x 13       as 11
//
// ASCII fields are fixed width: 7 chars "Sxxx.xx" (2 decimals) for positions and angles,
// "Sx.xxxx" (4 decimals) for cosines and quaternions, right-justified like printf("%7.2f"); the
// parser also accepts a sign in the first column, '+', and leading zeros. Values that do not fit
// saturate at +-999.99 / +-9.9999. Extended fields are 13 chars "Sx.xxxxxESxx" + blank.
// Binary floats are IEEE-754 single, little endian. 16-bit items (always 2 bytes per value,
// whatever the `F`/`f` mode): low byte first, 7 data bits per byte, 14-bit two's complement;
// the first byte of the record's first 16-bit item has bit 7 set (sync), every other byte of
// the 16-bit items has bit 7 clear. Full scale +-8192 counts = position +-300 cm, Euler +-180 deg,
// quaternion +-1. ASSUMPTION (brief: UNCERTAIN): inch mode keeps the same physical range,
// +-300/2.54 = +-118.11 in. Counts saturate at -8192..8191, so +1.0 is sent as 8191/8192.
//
// Detection limits (the protocol has no checksum). The parser rejects a record whose header,
// fixed bytes (space, CR LF, stylus shape), ASCII field shapes, 16-bit sync bits or float
// finiteness are wrong. It cannot detect: a changed digit inside an ASCII field, a flipped bit
// in a float's mantissa/exponent that keeps it finite, a changed 16-bit data bit, a wrong
// error letter, or a dropped/inserted byte in a list that has no fixed bytes after the damage
// (e.g. binary 2,4 with no trailing space: the damaged record is delivered, the next header is
// then misaligned and rejected). While hunting, a byte pattern inside valid data that happens to
// form a valid record is accepted; lists that end in a space or CR LF make that unlikely.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "components/devices/types.h"

namespace tactus::devices::fastrak {

// Output-list item numbers (parameter of `O`). 50..66 are the extended-precision ASCII items.
enum Item : int {
  kSpace = 0,
  kCrLf = 1,
  kPosition = 2,
  kRelPosition = 3,
  kEuler = 4,
  kXCos = 5,
  kYCos = 6,
  kZCos = 7,
  kQuaternion = 11,
  kStylus = 16,
  kPosition16 = 18,
  kEuler16 = 19,
  kQuaternion16 = 20,
  kExtSpace = 50,
  kExtCrLf = 51,
  kExtPosition = 52,
  kExtRelPosition = 53,
  kExtEuler = 54,
  kExtXCos = 55,
  kExtYCos = 56,
  kExtZCos = 57,
  kExtQuaternion = 61,
  kExtStylus = 66,
};
inline constexpr int kMaxStations = 4;
inline constexpr int kMaxItems = 32;         // per output list
inline constexpr int kMaxRecordBytes = 254;  // largest record the emulator accepts a list for
inline constexpr double kMetresPerInch = 0.0254;
inline constexpr double kMetresPerCentimetre = 0.01;
inline constexpr int k16BitFullScale = 8192;  // counts for the full-scale values below
inline constexpr double k16BitPositionCm = 300.0;
inline constexpr double k16BitEulerDeg = 180.0;

// True for every item number listed above.
bool is_item(int item);

// One station's output format. `binary` and `centimetres` are system-wide on the device
// (F/f, U/u) but kept here so one Format describes one station's records completely.
struct Format {
  bool binary = false;
  bool centimetres = false;
  std::vector<int> items{kPosition, kEuler, kCrLf};  // factory default 2,4,1
  friend bool operator==(const Format&, const Format&) = default;
};

// Bytes in one data record of this format, header included: factory 2,4,1 = 47 ASCII / 29
// binary. Unknown items count 0 (Parser::set_format rejects them).
size_t record_size(const Format& f);

// A decoded data record (type '0'), in the device's units. A field is present exactly when
// the format lists an item that carries it (18 fills position, 19 euler_deg, 20 quaternion).
struct Record {
  int station = 1;                                // 1..4
  uint8_t error = ' ';                            // ' ' = no error, else the device's BIT letter
  std::optional<std::array<double, 3>> position;  // inches or cm
  std::optional<std::array<double, 3>> rel_position;  // item 3: change since the last record
  std::optional<std::array<double, 3>> euler_deg;     // az, el, roll
  std::optional<std::array<double, 4>> quaternion;    // w, x, y, z
  // cosines[i] = receiver axis i in T (column i of R); present when any of 5/6/7 is listed,
  // rows that are not listed are zero.
  std::optional<std::array<std::array<double, 3>, 3>> cosines;
  std::optional<int> stylus;  // 0 or 1
  friend bool operator==(const Record&, const Record&) = default;
};

// Appends the record's bytes in format f (precondition: 1 <= r.station <= 4). A field the
// format needs but the record lacks is sent as zeros. ASCII values saturate to the field width,
// 16-bit values to the count range.
void encode_record(const Format& f, const Record& r, std::vector<uint8_t>& out);

// SI conversion for the adapter: p_m in metres; q from the record's quaternion (normalised) if
// present, else from euler_deg, else identity; euler_rad from euler_deg if present, else from q.
// sample_time_ns is left 0 (the adapter stamps it).
TrackerSample to_sample(const Record& r, bool centimetres);

// Emulator side: the record for a true pose in T (metres), carrying every field format f lists
// (rel_position is zero: the emulator fills it, it needs the previous record). The quaternion is
// normalised with w >= 0. Euler angles from R = Rz Ry Rx: el = atan2(-R20, hypot(R00, R10)) in
// [-90, 90], az = atan2(R10, R00), roll = atan2(R21, R22), both in (-180, 180]. Gimbal case
// (hypot(R00, R10) < 1e-9, el = +-90 deg): az and roll are not separable; roll is reported 0
// and az = atan2(-R01, R11) carries the whole rotation about the vertical.
Record from_pose(const Pose& pose_T, uint8_t error, const Format& f);

// Rotations (pure math, exposed for tests and the adapter).
std::array<double, 4> euler_to_quaternion(const std::array<double, 3>& euler_rad);
std::array<double, 3> quaternion_to_euler(const std::array<double, 4>& q);  // rad, as above
std::array<std::array<double, 3>, 3> quaternion_to_matrix(const std::array<double, 4>& q);

// 16-bit values. encode14 saturates counts to -8192..8191; `first` sets bit 7 of the low byte
// (the record's first 16-bit byte). decode14 ignores bit 7 of both bytes and sign-extends.
std::array<uint8_t, 2> encode14(int counts, bool first);
int decode14(uint8_t lo, uint8_t hi);

// ---- Host commands (bytes to send to the device). CR-terminated where the device needs it.
inline constexpr char kPoll = 'P';
inline constexpr char kContinuousOn = 'C';
inline constexpr char kContinuousOff = 'c';
inline constexpr char kAsciiOutput = 'F';
inline constexpr char kBinaryOutput = 'f';
inline constexpr char kInches = 'U';
inline constexpr char kCentimetres = 'u';
inline constexpr char kStatusQuery = 'S';
inline constexpr char kCompensationOn = 'D';
inline constexpr char kCompensationOff = 'd';
inline constexpr char kFactoryDefaults = 'W';
inline constexpr char kBuiltInTest = 'T';
inline constexpr char kSaveConfig = 0x0B;  // ^K
inline constexpr char kReinit = 0x19;      // ^Y
inline constexpr char kXon = 0x11;         // ^Q resume output
inline constexpr char kXoff = 0x13;        // ^S suspend output

std::string output_list(int station, std::span<const int> items);   // "O1,2,11,0\r"
std::string output_list_query(int station);                         // "O1\r"
std::string station_state(int station, bool on);                    // "l1,1\r"
std::string station_query(int station);                             // "l1\r"
std::string hemisphere(int station, double x, double y, double z);  // "H1,1,0,0\r"
// `x` (position) or `v` (attitude) adaptive filter: "x0.2,0.2,0.8,0.8\r".
std::string filter(char which, const std::array<double, 4>& params);
// Any letter with comma-separated numbers and CR: command('e', {1, 0}) = "e1,0\r".
std::string command(char letter, std::span<const double> params);

// ---- Non-data records (type '2'): replies to queries and command errors. Printable ASCII
// from '2' to CR LF: '2', station '1'..'4' (or ' ' for a command error), the command letter.
struct Reply {
  char station = ' ';
  char command = 0;  // 'S' status, 'E' command error, 'O', 'l', 'T', 'X', ...
  std::string text;  // the whole record, '2' to LF inclusive
  friend bool operator==(const Reply&, const Reply&) = default;
};
inline constexpr size_t kMaxReplyBytes = 160;

// System status record (`S`), 55 bytes: "2", station, "S", 3 hex flags (0x3F0 | bit0 binary,
// bit1 cm, bit2 compensation, bit3 continuous), 3 chars BIT error (spaces = none), blank, 2-char
// ID tag, 1 hex char station map (bit i = station i+1 active; ASSUMPTION), 2 blanks, 6-char
// firmware, 32-char system ID, CR LF. Text fields are space-padded / truncated to width.
struct Status {
  int station = 1;
  bool binary = false, centimetres = false, compensation = false, continuous = false;
  std::string bit_error = "   ";
  std::string id_tag = "F3";
  int station_map = 1;
  std::string firmware;
  std::string system_id;
  friend bool operator==(const Status&, const Status&) = default;
};
inline constexpr size_t kStatusBytes = 55;
std::string encode_status(const Status& s);
// nullopt unless `text` is a well-formed 55-byte status record. Text fields are kept padded.
std::optional<Status> decode_status(std::string_view text);

// Command error record: "2 E*ERROR*<command>*ERROR* EC<code> *PS<pos> *FL<field> *ST<st-1>"
// CR LF (spacing between the fields is an assumption). Codes: -1 field missing, -2 non-numeric,
// -3 out of range, -5 buffer overflow, -99 unknown command. Non-printable command bytes are
// sent as '?'.
struct CommandError {
  std::string command;
  int code = -99;
  int position = 0;  // character position in the command (1-based, 0 = unknown)
  int field = 0;     // field number (0 = the command letter)
  int station = 0;   // station - 1
  friend bool operator==(const CommandError&, const CommandError&) = default;
};
std::string encode_command_error(const CommandError& e);
std::optional<CommandError> decode_command_error(std::string_view text);

// `l<st><CR>` reply: "2", st, "l", four '0'/'1' (stations 1..4), CR LF = 9 bytes.
std::string encode_station_states(int station, const std::array<bool, 4>& on);
std::optional<std::array<bool, 4>> decode_station_states(std::string_view text);
// `O<st><CR>` reply: "2", st, "O", each item right-justified in 3 chars, CR LF (UNCERTAIN: the
// decoder accepts items separated by spaces and/or commas).
std::string encode_output_list(int station, std::span<const int> items);
std::optional<std::vector<int>> decode_output_list(std::string_view text);

// ---- Host-side stream parser, resynchronising on the record header.
//
// At each record boundary it expects a data record ('0', a station with a Format, a valid
// error byte, then exactly record_size bytes that pass the checks above) or a reply ('2',
// station or blank, a letter, printable bytes, CR LF within kMaxReplyBytes). Anything else is a
// violation: the parser counts one corrupt record when it loses sync, skips one byte (one
// resync per skipped byte) and tries again at the next byte until something valid is found. A
// rejected record is never delivered. Decisions depend only on the bytes, never on how they were
// split across feed() calls. feed() never throws.
class Parser {
 public:
  Parser();
  // Sets station 1..4's format; stations never set make their records invalid. Throws
  // std::invalid_argument for a bad station, an unknown item or more than kMaxItems items.
  void set_format(int station, const Format& f);
  void clear_format(int station);
  const std::optional<Format>& format(int station) const;
  // Appends every complete data record to `records` and every reply to `replies`.
  void feed(std::span<const uint8_t> bytes, std::vector<Record>& records,
            std::vector<Reply>& replies);
  // The same, discarding replies (they are still counted).
  void feed(std::span<const uint8_t> bytes, std::vector<Record>& records);
  // Drops buffered bytes (after a flush of the port); counters are kept.
  void reset();

  uint64_t records() const { return records_; }
  uint64_t replies() const { return replies_; }
  uint64_t corrupt() const { return corrupt_; }  // times sync was lost (records rejected)
  uint64_t resyncs() const { return resyncs_; }  // bytes skipped
  size_t buffered() const { return buf_.size() - head_; }

 private:
  enum class Scan { kNeedMore, kBad, kRecord, kReply };
  Scan scan(size_t& length, Record& record) const;

  std::array<std::optional<Format>, kMaxStations> formats_;
  std::vector<uint8_t> buf_;
  size_t head_ = 0;
  bool hunting_ = false;
  uint64_t records_ = 0, replies_ = 0, corrupt_ = 0, resyncs_ = 0;
};

}  // namespace tactus::devices::fastrak
