// FASTRAK data records (type '0'): output-list items, record formats, encoding a record,
// 16-bit values, and the conversion between a record and a pose in SI units. Part of the
// FASTRAK protocol (fastrak_protocol.h). Facts: docs/devices.md, "FASTRAK records" and
// "FASTRAK 16-bit items".
//
// Units and frames. Everything in a Record is in the device's units: position in inches (factory
// default) or centimetres (after `u`), angles in degrees, quaternion and direction cosines
// dimensionless. All of them are in the transmitter frame T (+X forward, away from the cable, +Z
// down). The attitude R maps receiver axes into T: R = Rz(az) * Ry(el) * Rx(roll), azimuth about
// Z, elevation about Y, roll about X (kTrackerEuler, devices/types.h). The quaternion is (w, x, y,
// z), scalar first on the wire. Direction cosines: item 5/6/7 is the receiver's X/Y/Z axis
// expressed in T, i.e. column 0/1/2 of R (the manual tabulates them as rows of the attitude matrix
// R^T: X = cA cE, sA cE, -sE).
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
//   16 / 66 stylus           2 (' ', '0'/'1')  2 (same two characters; see below)
//   18 pos16, 19 euler16     3 x 2        3 x 2
//   20 quat16                4 x 2        4 x 2
//   52-57 extended           3 x 13       as 2-7 (see below)
//   61 extended quaternion   4 x 13       as 11
//
// ASSUMPTION: in binary mode the stylus item is the same two characters as in ASCII (the
// sources give its size, 2, not its bytes), and the extended items are sent as their plain
// counterparts (float32 is already full precision; the sources define them for ASCII only).
//
// ASCII fields are fixed width: 7 chars "Sxxx.xx" (2 decimals) for positions and angles,
// "Sx.xxxx" (4 decimals) for cosines and quaternions, right-justified like printf("%7.2f"); the
// parser also accepts a sign in the first column, '+', and leading zeros. Values that do not fit
// saturate at +-999.99 / +-9.9999. Extended fields are 13 chars "Sx.xxxxxESxx" + blank.
// Binary floats are IEEE-754 single, little endian. 16-bit items (always 2 bytes per value,
// whatever the `F`/`f` mode): low byte first, 7 data bits per byte, 14-bit two's complement;
// the first byte of the record's first 16-bit item has bit 7 set (sync), every other byte of
// the 16-bit items has bit 7 clear. Full scale +-8192 counts = position +-300 cm, Euler +-180 deg,
// quaternion +-1. ASSUMPTION: inch mode keeps the same physical range, +-300/2.54 = +-118.11
// in; the sources do not say whether it rescales. Counts saturate at -8192..8191, so +1.0 is
// sent as 8191/8192.
//
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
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
// normalised with w >= 0. Euler angles of R = Rz Ry Rx (kTrackerEuler): el in [-90, 90], az and
// roll in [-180, 180]. Gimbal case (cos el below kGimbalCos, el = +-90 deg): az and roll are not
// separable; roll is reported 0 and az carries the whole rotation about the vertical.
Record from_pose(const Pose& pose_T, uint8_t error, const Format& f);

// 16-bit values. encode14 saturates counts to -8192..8191; `first` sets bit 7 of the low byte
// (the record's first 16-bit byte). decode14 ignores bit 7 of both bytes and sign-extends.
std::array<uint8_t, 2> encode14(int counts, bool first);
int decode14(uint8_t lo, uint8_t hi);

}  // namespace tactus::devices::fastrak
