#include "components/kernel/rng.h"

#include <cmath>

#include <xxhash.h>

namespace tactus {
namespace {

uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Rng::Rng(uint64_t seed, std::string_view instance, std::string_view stream) {
  // The key hashes the names with the seed; a NUL separates them so ("ab","c") != ("a","bc").
  XXH64_hash_t h = XXH3_64bits_withSeed(instance.data(), instance.size(), seed);
  const char sep = '\0';
  h = XXH3_64bits_withSeed(&sep, 1, h);
  key_ = XXH3_64bits_withSeed(stream.data(), stream.size(), h);
}

uint64_t Rng::next_u64() {
  ++counter_;
  return mix64(key_ + counter_ * 0x9e3779b97f4a7c15ULL);
}

double Rng::uniform() {
  return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
}

double Rng::normal() {
  for (;;) {
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

}  // namespace tactus
