#include "components/kernel/time.h"

#include <cctype>
#include <numeric>
#include <stdexcept>

namespace tactus {
namespace {

constexpr int64_t kNsPerS = 1'000'000'000;

// Parses a non-negative decimal "123.456" into mantissa / 10^scale, exactly.
struct Decimal {
  __int128 mantissa = 0;
  int scale = 0;
};

Decimal parse_decimal(std::string_view s, std::string_view what) {
  Decimal d;
  bool digits = false, point = false;
  for (char c : s) {
    if (c == '.' && !point) {
      point = true;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      digits = true;
      d.mantissa = d.mantissa * 10 + (c - '0');
      if (point) ++d.scale;
      // Below 10^19 with at most 18 decimals, every product formed below fits in 128 bits.
      if (d.mantissa >= static_cast<__int128>(10'000'000'000'000'000'000ULL) || d.scale > 18)
        throw std::invalid_argument("number too long: '" + std::string(s) +
                                    "' (at most 19 digits, 18 after the point)");
    } else {
      throw std::invalid_argument("expected " + std::string(what) + ", got '" + std::string(s) +
                                  "'");
    }
  }
  if (!digits)
    throw std::invalid_argument("expected " + std::string(what) + ", got '" + std::string(s) + "'");
  return d;
}

__int128 pow10(int n) {
  __int128 p = 1;
  while (n-- > 0) p *= 10;
  return p;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Splits "2.5 ms" into number and unit (the space is optional).
std::pair<std::string_view, std::string_view> split_unit(std::string_view s) {
  s = trim(s);
  size_t i = 0;
  while (i < s.size() &&
         (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' || s[i] == '/'))
    ++i;
  return {s.substr(0, i), trim(s.substr(i))};
}

}  // namespace

Rate::Rate(int64_t num_hz, int64_t den, Duration offset) : offset_(offset) {
  if (num_hz <= 0 || den <= 0)
    throw std::invalid_argument("a rate must be a positive frequency, got " +
                                std::to_string(num_hz) + "/" + std::to_string(den) + " Hz");
  if (offset.ns < 0) throw std::invalid_argument("a rate's offset must not be negative");
  const int64_t g = std::gcd(num_hz, den);
  num_ = num_hz / g;
  den_ = den / g;
  const __int128 step = static_cast<__int128>(kNsPerS) * den_;
  fast_k_ = step > INT64_MAX ? 0 : static_cast<int64_t>(INT64_MAX / step);
  period_ns_ = step % num_ == 0 && step / num_ <= INT64_MAX ? static_cast<int64_t>(step / num_) : 0;
}

Time Rate::activation_general(int64_t k) const {
  if (k <= fast_k_) return Time{offset_.ns + k * kNsPerS * den_ / num_};
  const __int128 t = static_cast<__int128>(k) * kNsPerS * den_ / num_;
  return Time{offset_.ns + static_cast<int64_t>(t)};
}

int64_t Rate::first_at_or_after(Time t) const {
  const int64_t rel = t.ns - offset_.ns;
  if (rel <= 0) return 0;
  // floor(k*P) >= rel  <=>  k*P >= rel (rel integer)  <=>  k >= rel*num/(1e9*den).
  const __int128 n = static_cast<__int128>(rel) * num_;
  const __int128 d = static_cast<__int128>(kNsPerS) * den_;
  return static_cast<int64_t>((n + d - 1) / d);
}

std::string Rate::to_string() const {
  std::string s = std::to_string(num_);
  if (den_ != 1) s += "/" + std::to_string(den_);
  s += " Hz";
  if (offset_.ns != 0) s += " + " + format_duration(offset_);
  return s;
}

Duration parse_duration(std::string_view text) {
  const auto [num, unit] = split_unit(text);
  int64_t unit_ns;
  if (unit == "s")
    unit_ns = kNsPerS;
  else if (unit == "ms")
    unit_ns = 1'000'000;
  else if (unit == "us")
    unit_ns = 1'000;
  else if (unit == "ns")
    unit_ns = 1;
  else
    throw std::invalid_argument(
        "expected a duration such as '10 s', '5 ms', '250 us' or '100 ns', "
        "got '" +
        std::string(trim(text)) + "'");
  const Decimal d = parse_decimal(num, "a duration such as '10 s' or '2.5 ms'");
  const __int128 scaled = d.mantissa * unit_ns;
  const __int128 p = pow10(d.scale);
  if (scaled % p != 0)
    throw std::invalid_argument("duration '" + std::string(trim(text)) +
                                "' is not a whole number of nanoseconds");
  const __int128 ns = scaled / p;
  if (ns > kMaxDuration.ns)
    throw std::invalid_argument("duration '" + std::string(trim(text)) + "' is too long (at most " +
                                format_duration(kMaxDuration) + ", about 31 years)");
  return Duration{static_cast<int64_t>(ns)};
}

Rate parse_rate(std::string_view text, Duration offset) {
  const auto [num, unit] = split_unit(text);
  int64_t mult;
  if (unit == "Hz")
    mult = 1;
  else if (unit == "kHz")
    mult = 1000;
  else
    throw std::invalid_argument("expected a rate such as '90 Hz', '1000/3 Hz' or '2 kHz', got '" +
                                std::string(trim(text)) + "'");
  const size_t slash = num.find('/');
  const Decimal n = parse_decimal(num.substr(0, slash), "a rate such as '90 Hz' or '1000/3 Hz'");
  __int128 den = pow10(n.scale);
  if (slash != std::string_view::npos) {
    const Decimal d = parse_decimal(num.substr(slash + 1), "a denominator such as '1000/3 Hz'");
    if (d.scale != 0) throw std::invalid_argument("a rate's denominator must be an integer");
    den *= d.mantissa;
  }
  const __int128 nm = n.mantissa * mult;
  if (nm <= 0 || den <= 0)
    throw std::invalid_argument("rate '" + std::string(trim(text)) + "' must be positive");
  if (nm > INT64_MAX || den > INT64_MAX)
    throw std::invalid_argument("rate '" + std::string(trim(text)) + "' has too many digits");
  // The period 1e9 den / nm ns must lie in [1 ns, kMaxDuration].
  if (nm > den * kNsPerS)
    throw std::invalid_argument("rate '" + std::string(trim(text)) +
                                "' is above 1 GHz: time counts whole nanoseconds, so activations "
                                "less than 1 ns apart cannot be told apart");
  if (den * kNsPerS > nm * kMaxDuration.ns)
    throw std::invalid_argument("rate '" + std::string(trim(text)) +
                                "' is too slow: its period is longer than " +
                                format_duration(kMaxDuration));
  return Rate(static_cast<int64_t>(nm), static_cast<int64_t>(den), offset);
}

std::string format_duration(Duration d) {
  std::string s = d.ns < 0 ? "-" : "";
  const uint64_t a = d.ns < 0 ? -static_cast<uint64_t>(d.ns) : static_cast<uint64_t>(d.ns);
  s += std::to_string(a / kNsPerS);
  uint64_t frac = a % kNsPerS;
  if (frac != 0) {
    std::string f = std::to_string(frac);
    f.insert(0, 9 - f.size(), '0');
    while (f.back() == '0') f.pop_back();
    s += "." + f;
  }
  return s + " s";
}

std::string format_time(Time t) {
  return format_duration(Duration{t.ns});
}

}  // namespace tactus
