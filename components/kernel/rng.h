// Counter-based random streams and the kernel's own distributions.
//
// Every stream is keyed by (master seed, instance name, stream name); draw i is a pure function
// of (key, i): SplitMix64's finaliser applied to key + (i + 1) * golden gamma. A stream's whole
// state is its counter, so checkpoints save one integer, and adding a stream to one component
// never shifts the numbers another component sees. The distributions are written here rather
// than taken from <random>, whose distributions differ between standard libraries.
#pragma once

#include <cstdint>
#include <string_view>

namespace tactus {

class Rng {
 public:
  Rng(uint64_t seed, std::string_view instance, std::string_view stream);
  // A stream with an explicit key (tests, tools); draw i is SplitMix64's output i from `key`.
  static Rng with_key(uint64_t key) {
    Rng r;
    r.key_ = key;
    return r;
  }
  // Raw 64 random bits.
  uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal (Marsaglia's polar method; the second variate is not kept, so the state
  // remains the counter alone).
  double normal();
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

  uint64_t counter() const { return counter_; }
  void set_counter(uint64_t c) { counter_ = c; }
  uint64_t key() const { return key_; }

 private:
  Rng() = default;
  uint64_t key_ = 0;
  uint64_t counter_ = 0;
};

}  // namespace tactus
