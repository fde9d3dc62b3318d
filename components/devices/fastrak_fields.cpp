#include "components/devices/fastrak_fields.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "components/devices/fastrak_record.h"

namespace tactus::devices::fastrak::detail {
namespace {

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

}  // namespace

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

void put_value(Enc e, Field f, bool centimetres, double v, bool& first16,
               std::vector<uint8_t>& out) {
  switch (e) {
    case Enc::kAscii:
      put_ascii(v, decimals(f), out);
      break;
    case Enc::kAsciiExt:
      put_ascii_ext(v, out);
      break;
    case Enc::kFloat:
      put_float(v, out);
      break;
    case Enc::kBits16: {
      const double c = finite_or_zero(v) / full_scale(f, centimetres);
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

std::optional<double> parse_value(Enc e, Field f, bool centimetres, const uint8_t* p,
                                  bool& first16) {
  switch (e) {
    case Enc::kAscii:
      return parse_ascii(p, decimals(f));
    case Enc::kAsciiExt:
      return parse_ascii_ext(p);
    case Enc::kFloat:
      return parse_float(p);
    case Enc::kBits16:
      if ((p[0] >= 0x80) != first16 || p[1] >= 0x80) return std::nullopt;
      first16 = false;
      return decode14(p[0], p[1]) * full_scale(f, centimetres) / k16BitFullScale;
    case Enc::kFixed:
      break;
  }
  return std::nullopt;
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

}  // namespace tactus::devices::fastrak::detail
