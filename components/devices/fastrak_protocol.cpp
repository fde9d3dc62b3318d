#include "components/devices/fastrak_protocol.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace tactus::devices::fastrak {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

// What an item carries, independent of the encoding.
enum class Field { kSpace, kCrLf, kPosition, kRelPosition, kEuler, kCos, kQuaternion, kStylus };
// How its values are written.
enum class Enc { kFixed, kAscii, kAsciiExt, kFloat, kBits16 };

struct ItemDesc {
  Field field;
  int values;   // numbers in the item (0 for fixed bytes)
  int cos_row;  // 0..2 for direction cosines
  bool ext;     // extended-precision ASCII
  bool bits16;  // 16-bit item
};

std::optional<ItemDesc> describe(int item) {
  const bool ext = item >= 50;
  switch (ext ? item - 50 : item) {
    case kSpace:
      return ItemDesc{Field::kSpace, 0, 0, ext, false};
    case kCrLf:
      return ItemDesc{Field::kCrLf, 0, 0, ext, false};
    case kPosition:
      return ItemDesc{Field::kPosition, 3, 0, ext, false};
    case kRelPosition:
      return ItemDesc{Field::kRelPosition, 3, 0, ext, false};
    case kEuler:
      return ItemDesc{Field::kEuler, 3, 0, ext, false};
    case kXCos:
      return ItemDesc{Field::kCos, 3, 0, ext, false};
    case kYCos:
      return ItemDesc{Field::kCos, 3, 1, ext, false};
    case kZCos:
      return ItemDesc{Field::kCos, 3, 2, ext, false};
    case kQuaternion:
      return ItemDesc{Field::kQuaternion, 4, 0, ext, false};
    case kStylus:
      return ItemDesc{Field::kStylus, 0, 0, ext, false};
    case kPosition16:
      if (!ext) return ItemDesc{Field::kPosition, 3, 0, false, true};
      break;
    case kEuler16:
      if (!ext) return ItemDesc{Field::kEuler, 3, 0, false, true};
      break;
    case kQuaternion16:
      if (!ext) return ItemDesc{Field::kQuaternion, 4, 0, false, true};
      break;
  }
  return std::nullopt;
}

Enc encoding(const ItemDesc& d, bool binary) {
  if (d.values == 0) return Enc::kFixed;
  if (d.bits16) return Enc::kBits16;
  if (binary) return Enc::kFloat;
  return d.ext ? Enc::kAsciiExt : Enc::kAscii;
}

size_t value_width(Enc e) {
  switch (e) {
    case Enc::kAscii:
      return 7;
    case Enc::kAsciiExt:
      return 13;
    case Enc::kFloat:
      return 4;
    case Enc::kBits16:
      return 2;
    case Enc::kFixed:
      break;
  }
  return 0;
}

size_t item_size(const ItemDesc& d, bool binary) {
  if (d.values == 0) return d.field == Field::kSpace ? 1 : 2;
  return static_cast<size_t>(d.values) * value_width(encoding(d, binary));
}

// ASCII decimals: 2 for positions and angles, 4 for cosines and quaternions.
int decimals(Field f) {
  return f == Field::kCos || f == Field::kQuaternion ? 4 : 2;
}

// 16-bit full-scale value in device units.
double full_scale(Field f, bool centimetres) {
  switch (f) {
    case Field::kPosition:
      return centimetres ? k16BitPositionCm : k16BitPositionCm / 2.54;
    case Field::kEuler:
      return k16BitEulerDeg;
    default:
      return 1.0;
  }
}

double finite_or_zero(double v) {
  return std::isfinite(v) ? v : 0.0;
}

void put_ascii(double v, int dec, std::vector<uint8_t>& out) {
  const double limit = dec == 2 ? 999.99 : 9.9999;
  v = std::clamp(finite_or_zero(v), -limit, limit);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%7.*f", dec, v);
  out.insert(out.end(), buf, buf + 7);
}

void put_ascii_ext(double v, std::vector<uint8_t>& out) {
  v = std::clamp(finite_or_zero(v), -9.99999e99, 9.99999e99);
  if (std::fabs(v) < 1e-99) v = 0.0;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%+.5E", v);  // "+1.23456E+01"
  if (buf[0] == '+') buf[0] = ' ';
  out.insert(out.end(), buf, buf + 12);
  out.push_back(' ');
}

void put_float(double v, std::vector<uint8_t>& out) {
  constexpr double kMax = std::numeric_limits<float>::max();
  const auto bits =
      std::bit_cast<uint32_t>(static_cast<float>(std::clamp(finite_or_zero(v), -kMax, kMax)));
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

bool is_digit(uint8_t c) {
  return c >= '0' && c <= '9';
}

// "Sxxx.xx" / "Sx.xxxx": leading blanks, optional sign, at least one digit, the point at its
// fixed column, `dec` digits.
std::optional<double> parse_ascii(const uint8_t* p, int dec) {
  const int dot = 6 - dec;
  if (p[dot] != '.') return std::nullopt;
  int i = 0;
  while (i < dot && p[i] == ' ') ++i;
  double sign = 1.0;
  if (i < dot && (p[i] == '-' || p[i] == '+')) sign = p[i++] == '-' ? -1.0 : 1.0;
  if (i == dot) return std::nullopt;
  int64_t n = 0;
  for (; i < dot; ++i) {
    if (!is_digit(p[i])) return std::nullopt;
    n = n * 10 + (p[i] - '0');
  }
  int64_t frac = 0, scale = 1;
  for (i = dot + 1; i < 7; ++i) {
    if (!is_digit(p[i])) return std::nullopt;
    frac = frac * 10 + (p[i] - '0');
    scale *= 10;
  }
  // One correctly rounded division: "123.45" gives exactly the double nearest 123.45.
  return sign * static_cast<double>(n * scale + frac) / static_cast<double>(scale);
}

// "Sx.xxxxxESxx" + blank.
std::optional<double> parse_ascii_ext(const uint8_t* p) {
  if (p[0] != ' ' && p[0] != '+' && p[0] != '-') return std::nullopt;
  if (!is_digit(p[1]) || p[2] != '.' || (p[8] != 'E' && p[8] != 'e') ||
      (p[9] != '+' && p[9] != '-') || !is_digit(p[10]) || !is_digit(p[11]) || p[12] != ' ')
    return std::nullopt;
  for (int i = 3; i < 8; ++i)
    if (!is_digit(p[i])) return std::nullopt;
  const char* s = reinterpret_cast<const char*>(p) + 1;
  double v = 0;
  const auto r = std::from_chars(s, s + 11, v);
  if (r.ec != std::errc() || r.ptr != s + 11 || !std::isfinite(v)) return std::nullopt;
  return p[0] == '-' ? -v : v;
}

std::optional<double> parse_float(const uint8_t* p) {
  uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) bits |= static_cast<uint32_t>(p[i]) << (8 * i);
  const float f = std::bit_cast<float>(bits);
  if (!std::isfinite(f)) return std::nullopt;
  return f;
}

bool is_letter(uint8_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool valid_error_byte(uint8_t c) {
  return c == ' ' || is_letter(c);
}

bool printable(uint8_t c) {
  return c >= 0x20 && c <= 0x7E;
}

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string pad(std::string_view s, size_t width) {
  std::string r(s.substr(0, width));
  r.resize(width, ' ');
  return r;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool reply_station(char c) {
  return c == ' ' || (c >= '1' && c <= '4');
}

// Parses an optionally blank-prefixed integer at the start of `s`; advances `s` past it.
std::optional<int> take_int(std::string_view& s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc()) return std::nullopt;
  s.remove_prefix(static_cast<size_t>(r.ptr - s.data()));
  return v;
}

// Strips `prefix` (after optional blanks) from `s`.
bool take(std::string_view& s, std::string_view prefix) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  if (!s.starts_with(prefix)) return false;
  s.remove_prefix(prefix.size());
  return true;
}

}  // namespace

bool is_item(int item) {
  return describe(item).has_value();
}

size_t record_size(const Format& f) {
  size_t n = 3;
  for (int item : f.items)
    if (const auto d = describe(item)) n += item_size(*d, f.binary);
  return n;
}

void encode_record(const Format& f, const Record& r, std::vector<uint8_t>& out) {
  out.push_back('0');
  out.push_back(static_cast<uint8_t>('0' + r.station));
  out.push_back(r.error);
  bool first16 = true;
  for (int item : f.items) {
    const auto d = describe(item);
    if (!d) continue;
    std::array<double, 4> v{};
    switch (d->field) {
      case Field::kSpace:
        out.push_back(' ');
        continue;
      case Field::kCrLf:
        out.insert(out.end(), {'\r', '\n'});
        continue;
      case Field::kStylus:
        out.push_back(' ');
        out.push_back(r.stylus.value_or(0) ? '1' : '0');
        continue;
      case Field::kPosition:
        if (r.position) std::copy_n(r.position->begin(), 3, v.begin());
        break;
      case Field::kRelPosition:
        if (r.rel_position) std::copy_n(r.rel_position->begin(), 3, v.begin());
        break;
      case Field::kEuler:
        if (r.euler_deg) std::copy_n(r.euler_deg->begin(), 3, v.begin());
        break;
      case Field::kCos:
        if (r.cosines) std::copy_n((*r.cosines)[d->cos_row].begin(), 3, v.begin());
        break;
      case Field::kQuaternion:
        if (r.quaternion) v = *r.quaternion;
        break;
    }
    const Enc e = encoding(*d, f.binary);
    for (int i = 0; i < d->values; ++i) {
      switch (e) {
        case Enc::kAscii:
          put_ascii(v[i], decimals(d->field), out);
          break;
        case Enc::kAsciiExt:
          put_ascii_ext(v[i], out);
          break;
        case Enc::kFloat:
          put_float(v[i], out);
          break;
        case Enc::kBits16: {
          const double c = finite_or_zero(v[i]) / full_scale(d->field, f.centimetres);
          const double counts = std::clamp(std::round(c * k16BitFullScale), -8192.0, 8191.0);
          const auto b = encode14(static_cast<int>(counts), first16);
          first16 = false;
          out.insert(out.end(), b.begin(), b.end());
          break;
        }
        case Enc::kFixed:
          break;
      }
    }
  }
}

std::array<uint8_t, 2> encode14(int counts, bool first) {
  const int v = std::clamp(counts, -8192, 8191) & 0x3FFF;
  return {static_cast<uint8_t>((v & 0x7F) | (first ? 0x80 : 0)),
          static_cast<uint8_t>((v >> 7) & 0x7F)};
}

int decode14(uint8_t lo, uint8_t hi) {
  const int v = (lo & 0x7F) | ((hi & 0x7F) << 7);
  return (v & 0x2000) ? v - 0x4000 : v;
}

std::array<std::array<double, 3>, 3> quaternion_to_matrix(const std::array<double, 4>& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

std::array<double, 4> euler_to_quaternion(const std::array<double, 3>& e) {
  const double cz = std::cos(e[0] / 2), sz = std::sin(e[0] / 2);
  const double cy = std::cos(e[1] / 2), sy = std::sin(e[1] / 2);
  const double cx = std::cos(e[2] / 2), sx = std::sin(e[2] / 2);
  return {cz * cy * cx + sz * sy * sx, cz * cy * sx - sz * sy * cx, cz * sy * cx + sz * cy * sx,
          sz * cy * cx - cz * sy * sx};
}

std::array<double, 3> quaternion_to_euler(const std::array<double, 4>& q) {
  const auto R = quaternion_to_matrix(q);
  const double ce = std::hypot(R[0][0], R[1][0]);
  const double el = std::atan2(-R[2][0], ce);
  if (ce < 1e-9) return {std::atan2(-R[0][1], R[1][1]), el, 0.0};
  return {std::atan2(R[1][0], R[0][0]), el, std::atan2(R[2][1], R[2][2])};
}

TrackerSample to_sample(const Record& r, bool centimetres) {
  TrackerSample s;
  const double m = centimetres ? kMetresPerCentimetre : kMetresPerInch;
  if (r.position)
    for (int i = 0; i < 3; ++i) s.p_m[i] = (*r.position)[i] * m;
  std::optional<std::array<double, 3>> euler_rad;
  if (r.euler_deg)
    euler_rad = std::array<double, 3>{(*r.euler_deg)[0] / kDeg, (*r.euler_deg)[1] / kDeg,
                                      (*r.euler_deg)[2] / kDeg};
  double n = 0;
  if (r.quaternion) {
    const auto& q = *r.quaternion;
    n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  }
  if (n > 1e-9) {
    for (int i = 0; i < 4; ++i) s.q[i] = (*r.quaternion)[i] / n;
  } else if (euler_rad) {
    s.q = euler_to_quaternion(*euler_rad);
  }
  s.euler_rad = euler_rad ? *euler_rad : quaternion_to_euler(s.q);
  s.error = r.error;
  return s;
}

Record from_pose(const Pose& pose, uint8_t error, const Format& f) {
  Record r;
  r.error = error;
  std::array<double, 4> q = pose.q;
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n > 1e-12 && std::isfinite(n)) {
    const double divisor = q[0] < 0 ? -n : n;
    for (double& c : q) c /= divisor;
  } else {
    q = {1, 0, 0, 0};
  }
  const double unit = f.centimetres ? kMetresPerCentimetre : kMetresPerInch;
  const auto R = quaternion_to_matrix(q);
  for (int item : f.items) {
    const auto d = describe(item);
    if (!d) continue;
    switch (d->field) {
      case Field::kPosition:
        r.position = {pose.p_m[0] / unit, pose.p_m[1] / unit, pose.p_m[2] / unit};
        break;
      case Field::kRelPosition:
        r.rel_position = std::array<double, 3>{};
        break;
      case Field::kEuler: {
        const auto e = quaternion_to_euler(q);
        r.euler_deg = {e[0] * kDeg, e[1] * kDeg, e[2] * kDeg};
        break;
      }
      case Field::kCos:
        if (!r.cosines) r.cosines.emplace();
        for (int i = 0; i < 3; ++i) (*r.cosines)[d->cos_row][i] = R[i][d->cos_row];
        break;
      case Field::kQuaternion:
        r.quaternion = q;
        break;
      case Field::kStylus:
        r.stylus = 0;
        break;
      case Field::kSpace:
      case Field::kCrLf:
        break;
    }
  }
  return r;
}

// ---- Commands.

std::string output_list(int station, std::span<const int> items) {
  std::string s = "O" + std::to_string(station);
  for (int item : items) s += "," + std::to_string(item);
  return s + "\r";
}
std::string output_list_query(int station) {
  return "O" + std::to_string(station) + "\r";
}
std::string station_state(int station, bool on) {
  return "l" + std::to_string(station) + (on ? ",1\r" : ",0\r");
}
std::string station_query(int station) {
  return "l" + std::to_string(station) + "\r";
}
std::string hemisphere(int station, double x, double y, double z) {
  return "H" + std::to_string(station) + "," + number(x) + "," + number(y) + "," + number(z) + "\r";
}
std::string filter(char which, const std::array<double, 4>& p) {
  return command(which, p);
}
std::string command(char letter, std::span<const double> params) {
  std::string s(1, letter);
  for (size_t i = 0; i < params.size(); ++i) s += (i ? "," : "") + number(params[i]);
  return s + "\r";
}

// ---- Replies.

std::string encode_status(const Status& s) {
  const int flags = 0x3F0 | (s.binary ? 1 : 0) | (s.centimetres ? 2 : 0) |
                    (s.compensation ? 4 : 0) | (s.continuous ? 8 : 0);
  char head[8];
  std::snprintf(head, sizeof head, "2%cS%03X", static_cast<char>('0' + s.station), flags);
  char map[2];
  std::snprintf(map, sizeof map, "%X", s.station_map & 0xF);
  return std::string(head) + pad(s.bit_error, 3) + " " + pad(s.id_tag, 2) + map + "  " +
         pad(s.firmware, 6) + pad(s.system_id, 32) + "\r\n";
}

std::optional<Status> decode_status(std::string_view t) {
  if (t.size() != kStatusBytes || t[0] != '2' || t[1] < '1' || t[1] > '4' || t[2] != 'S' ||
      t[53] != '\r' || t[54] != '\n')
    return std::nullopt;
  int flags = 0;
  for (int i = 3; i < 6; ++i) {
    const int h = hex_value(t[i]);
    if (h < 0) return std::nullopt;
    flags = flags * 16 + h;
  }
  const int map = hex_value(t[12]);
  if (map < 0) return std::nullopt;
  Status s;
  s.station = t[1] - '0';
  s.binary = flags & 1;
  s.centimetres = flags & 2;
  s.compensation = flags & 4;
  s.continuous = flags & 8;
  s.bit_error = std::string(t.substr(6, 3));
  s.id_tag = std::string(t.substr(10, 2));
  s.station_map = map;
  s.firmware = std::string(t.substr(15, 6));
  s.system_id = std::string(t.substr(21, 32));
  return s;
}

std::string encode_command_error(const CommandError& e) {
  std::string cmd = e.command.substr(0, 100);
  for (char& c : cmd)
    if (!printable(static_cast<uint8_t>(c))) c = '?';
  return "2 E*ERROR*" + cmd + "*ERROR* EC" + std::to_string(e.code) + " *PS" +
         std::to_string(e.position) + " *FL" + std::to_string(e.field) + " *ST" +
         std::to_string(e.station) + "\r\n";
}

std::optional<CommandError> decode_command_error(std::string_view t) {
  constexpr std::string_view kHead = "2 E*ERROR*", kMid = "*ERROR* EC";
  if (!t.starts_with(kHead) || !t.ends_with("\r\n")) return std::nullopt;
  t.remove_suffix(2);
  const size_t mid = t.rfind(kMid);
  if (mid == std::string_view::npos || mid < kHead.size()) return std::nullopt;
  CommandError e;
  e.command = std::string(t.substr(kHead.size(), mid - kHead.size()));
  t.remove_prefix(mid + kMid.size());
  const auto code = take_int(t);
  if (!code) return std::nullopt;
  e.code = *code;
  std::optional<int> v;
  if (!take(t, "*PS") || !(v = take_int(t))) return std::nullopt;
  e.position = *v;
  if (!take(t, "*FL") || !(v = take_int(t))) return std::nullopt;
  e.field = *v;
  if (!take(t, "*ST") || !(v = take_int(t))) return std::nullopt;
  e.station = *v;
  if (!t.empty()) return std::nullopt;
  return e;
}

std::string encode_station_states(int station, const std::array<bool, 4>& on) {
  std::string s = "2";
  s += static_cast<char>('0' + station);
  s += 'l';
  for (bool b : on) s += b ? '1' : '0';
  return s + "\r\n";
}

std::optional<std::array<bool, 4>> decode_station_states(std::string_view t) {
  if (t.size() != 9 || t[0] != '2' || t[1] < '1' || t[1] > '4' || t[2] != 'l' || t[7] != '\r' ||
      t[8] != '\n')
    return std::nullopt;
  std::array<bool, 4> on{};
  for (int i = 0; i < 4; ++i) {
    if (t[3 + i] != '0' && t[3 + i] != '1') return std::nullopt;
    on[i] = t[3 + i] == '1';
  }
  return on;
}

std::string encode_output_list(int station, std::span<const int> items) {
  std::string s = "2";
  s += static_cast<char>('0' + station);
  s += 'O';
  for (int item : items) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%3d", item);
    s += buf;
  }
  return s + "\r\n";
}

std::optional<std::vector<int>> decode_output_list(std::string_view t) {
  if (t.size() < 5 || t[0] != '2' || t[1] < '1' || t[1] > '4' || t[2] != 'O' ||
      !t.ends_with("\r\n"))
    return std::nullopt;
  t = t.substr(3, t.size() - 5);
  std::vector<int> items;
  while (true) {
    while (!t.empty() && (t.front() == ' ' || t.front() == ',')) t.remove_prefix(1);
    if (t.empty()) return items;
    const auto v = take_int(t);
    if (!v) return std::nullopt;
    items.push_back(*v);
  }
}

// ---- Parser.

Parser::Parser() = default;

void Parser::set_format(int station, const Format& f) {
  if (station < 1 || station > kMaxStations)
    throw std::invalid_argument("fastrak: station must be 1..4, got " + std::to_string(station));
  if (f.items.size() > static_cast<size_t>(kMaxItems))
    throw std::invalid_argument("fastrak: an output list holds at most 32 items");
  for (int item : f.items)
    if (!is_item(item))
      throw std::invalid_argument("fastrak: unknown output-list item " + std::to_string(item));
  formats_[station - 1] = f;
}

void Parser::clear_format(int station) {
  if (station >= 1 && station <= kMaxStations) formats_[station - 1].reset();
}

const std::optional<Format>& Parser::format(int station) const {
  static const std::optional<Format> kNone;
  return station >= 1 && station <= kMaxStations ? formats_[station - 1] : kNone;
}

void Parser::reset() {
  buf_.clear();
  head_ = 0;
}

Parser::Scan Parser::scan(size_t& length, Record& rec) const {
  const uint8_t* p = buf_.data() + head_;
  const size_t avail = buf_.size() - head_;
  if (avail == 0) return Scan::kNeedMore;
  if (p[0] == '2') {
    if (avail < 2) return Scan::kNeedMore;
    if (!reply_station(static_cast<char>(p[1]))) return Scan::kBad;
    if (avail < 3) return Scan::kNeedMore;
    if (!is_letter(p[2])) return Scan::kBad;
    for (size_t i = 3; i + 2 <= kMaxReplyBytes; ++i) {  // CR at i, LF at i + 1
      if (i >= avail) return Scan::kNeedMore;
      if (p[i] == '\r') {
        if (i + 1 >= avail) return Scan::kNeedMore;
        if (p[i + 1] != '\n') return Scan::kBad;
        length = i + 2;
        return Scan::kReply;
      }
      if (!printable(p[i])) return Scan::kBad;
    }
    return Scan::kBad;
  }
  if (p[0] != '0') return Scan::kBad;
  if (avail < 2) return Scan::kNeedMore;
  const int station = p[1] - '0';
  if (station < 1 || station > kMaxStations || !formats_[station - 1]) return Scan::kBad;
  if (avail < 3) return Scan::kNeedMore;
  if (!valid_error_byte(p[2])) return Scan::kBad;
  const Format& f = *formats_[station - 1];
  const size_t size = record_size(f);
  if (avail < size) return Scan::kNeedMore;

  rec = Record{};
  rec.station = station;
  rec.error = p[2];
  size_t at = 3;
  bool first16 = true;
  for (int item : f.items) {
    const ItemDesc d = *describe(item);
    const uint8_t* q = p + at;
    at += item_size(d, f.binary);
    switch (d.field) {
      case Field::kSpace:
        if (q[0] != ' ') return Scan::kBad;
        continue;
      case Field::kCrLf:
        if (q[0] != '\r' || q[1] != '\n') return Scan::kBad;
        continue;
      case Field::kStylus:
        if (q[0] != ' ' || (q[1] != '0' && q[1] != '1')) return Scan::kBad;
        rec.stylus = q[1] - '0';
        continue;
      default:
        break;
    }
    const Enc e = encoding(d, f.binary);
    const size_t w = value_width(e);
    std::array<double, 4> v{};
    for (int i = 0; i < d.values; ++i, q += w) {
      std::optional<double> x;
      switch (e) {
        case Enc::kAscii:
          x = parse_ascii(q, decimals(d.field));
          break;
        case Enc::kAsciiExt:
          x = parse_ascii_ext(q);
          break;
        case Enc::kFloat:
          x = parse_float(q);
          break;
        case Enc::kBits16:
          if ((q[0] >= 0x80) != first16 || q[1] >= 0x80) return Scan::kBad;
          first16 = false;
          x = decode14(q[0], q[1]) * full_scale(d.field, f.centimetres) / k16BitFullScale;
          break;
        case Enc::kFixed:
          break;
      }
      if (!x) return Scan::kBad;
      v[i] = *x;
    }
    const std::array<double, 3> v3{v[0], v[1], v[2]};
    switch (d.field) {
      case Field::kPosition:
        rec.position = v3;
        break;
      case Field::kRelPosition:
        rec.rel_position = v3;
        break;
      case Field::kEuler:
        rec.euler_deg = v3;
        break;
      case Field::kQuaternion:
        rec.quaternion = v;
        break;
      case Field::kCos:
        if (!rec.cosines) rec.cosines.emplace();
        (*rec.cosines)[d.cos_row] = v3;
        break;
      default:
        break;
    }
  }
  length = size;
  return Scan::kRecord;
}

void Parser::feed(std::span<const uint8_t> bytes, std::vector<Record>& records,
                  std::vector<Reply>& replies) {
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  while (true) {
    size_t length = 0;
    Record rec;
    const Scan s = scan(length, rec);
    if (s == Scan::kNeedMore) break;
    if (s == Scan::kBad) {
      if (!hunting_) ++corrupt_;
      hunting_ = true;
      ++resyncs_;
      ++head_;
      continue;
    }
    hunting_ = false;
    if (s == Scan::kRecord) {
      records.push_back(rec);
      ++records_;
    } else {
      const auto* c = reinterpret_cast<const char*>(buf_.data() + head_);
      replies.push_back(Reply{c[1], c[2], std::string(c, length)});
      ++replies_;
    }
    head_ += length;
  }
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(head_));
  head_ = 0;
}

void Parser::feed(std::span<const uint8_t> bytes, std::vector<Record>& records) {
  std::vector<Reply> replies;
  feed(bytes, records, replies);
}

}  // namespace tactus::devices::fastrak
