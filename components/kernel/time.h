// Simulated time: integer nanoseconds in strong types, and rational rates.
//
// The scheduler never uses floating-point time. A Rate is a rational frequency num/den Hz with
// an integer offset; its k-th activation is computed from k alone (t_k = offset +
// floor(k * 1e9 * den / num) ns), so rates that do not divide a second (90 Hz, 120 Hz) never
// drift, however long the run.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace tactus {

// A span of simulated time in nanoseconds.
struct Duration {
  int64_t ns = 0;
  static constexpr Duration seconds(int64_t s) { return {s * 1'000'000'000}; }
  static constexpr Duration millis(int64_t ms) { return {ms * 1'000'000}; }
  double to_seconds() const { return static_cast<double>(ns) * 1e-9; }
  friend constexpr auto operator<=>(Duration, Duration) = default;
  friend constexpr Duration operator+(Duration a, Duration b) { return {a.ns + b.ns}; }
  friend constexpr Duration operator-(Duration a, Duration b) { return {a.ns - b.ns}; }
};

// A point of simulated time: nanoseconds since the start of the run.
struct Time {
  int64_t ns = 0;
  double to_seconds() const { return static_cast<double>(ns) * 1e-9; }
  friend constexpr auto operator<=>(Time, Time) = default;
  friend constexpr Time operator+(Time t, Duration d) { return {t.ns + d.ns}; }
  friend constexpr Duration operator-(Time a, Time b) { return {a.ns - b.ns}; }
};

inline constexpr Time kTimeMax{INT64_MAX};
// The longest duration or point in time a schedule can write (10^18 ns, about 31.7 years).
// Every activation time of a run stays below offset + duration + period, at most three of
// these: far from INT64_MAX, so no sum of schedule times can overflow.
inline constexpr Duration kMaxDuration{1'000'000'000'000'000'000};

// A rational rate num/den Hz (num, den > 0, stored reduced) with an offset.
class Rate {
 public:
  Rate() = default;
  // Throws std::invalid_argument if num or den is not positive or the offset is negative.
  Rate(int64_t num_hz, int64_t den = 1, Duration offset = {});
  static Rate hz(int64_t f) { return Rate(f); }

  int64_t num() const { return num_; }
  int64_t den() const { return den_; }
  Duration offset() const { return offset_; }
  // Time of the k-th activation (k >= 0).
  Time activation(int64_t k) const {
    if (period_ns_ > 0 && k <= fast_k_) return Time{offset_.ns + k * period_ns_};
    return activation_general(k);
  }
  // Smallest k whose activation time is at or after t.
  int64_t first_at_or_after(Time t) const;
  double hz_value() const { return static_cast<double>(num_) / static_cast<double>(den_); }
  // "90 Hz", "1000/3 Hz", with " + 2 ms" when there is an offset.
  std::string to_string() const;
  friend bool operator==(const Rate&, const Rate&) = default;

 private:
  int64_t num_ = 1, den_ = 1;
  Duration offset_{};
  Time activation_general(int64_t k) const;
  int64_t fast_k_ = 0;     // for k <= fast_k_, k * 1e9 * den fits in int64
  int64_t period_ns_ = 0;  // 1e9 * den / num when that is a whole number, else 0
};

// Parses "10 s", "2.5 ms", "250 us", "7 ns", "1.000000001 s" exactly (no floating point), at
// most kMaxDuration. Throws std::invalid_argument with a message saying what was expected.
Duration parse_duration(std::string_view text);
// Parses "90 Hz", "1000/3 Hz", "0.5 Hz", "2 kHz" exactly; the rate is at most 1 GHz and its
// period at most kMaxDuration.
Rate parse_rate(std::string_view text, Duration offset = {});
// Exact decimal seconds: "1.5 s", "0.011111111 s", "0 s".
std::string format_time(Time t);
std::string format_duration(Duration d);

}  // namespace tactus
