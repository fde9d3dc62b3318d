// Counter-based random streams and the kernel's distributions.
#include "components/kernel/rng.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <xxhash.h>

namespace tactus {
namespace {

TEST(Rng, DrawsAreSplitMix64FromTheKey) {
  // Published SplitMix64 outputs for state 0 (Vigna's reference implementation).
  Rng r = Rng::with_key(0);
  EXPECT_EQ(r.next_u64(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(r.next_u64(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(r.next_u64(), 0x06c45d188009454fULL);
  EXPECT_EQ(r.counter(), 3u);
}

TEST(Rng, KeyComesFromSeedInstanceAndStream) {
  // Recompute the documented key derivation with xxHash directly.
  const std::string inst = "noise", stream = "gauss";
  uint64_t h = XXH3_64bits_withSeed(inst.data(), inst.size(), 42);
  const char sep = '\0';
  h = XXH3_64bits_withSeed(&sep, 1, h);
  h = XXH3_64bits_withSeed(stream.data(), stream.size(), h);
  EXPECT_EQ(Rng(42, inst, stream).key(), h);
  // Names are separated: ("ab", "c") and ("a", "bc") are different streams.
  EXPECT_NE(Rng(1, "ab", "c").key(), Rng(1, "a", "bc").key());
  EXPECT_NE(Rng(1, "x", "s").key(), Rng(2, "x", "s").key());
}

TEST(Rng, StateIsTheCounter) {
  Rng a(3, "i", "s"), b(3, "i", "s");
  for (int i = 0; i < 10; ++i) a.next_u64();
  b.set_counter(10);
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, UniformHasTheRightMoments) {
  Rng r(1, "u", "s");
  const int n = 200'000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Standard error of the mean: sqrt(1/12 / n) = 6.5e-4; allow 5 of them.
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 2e-3);
}

TEST(Rng, NormalHasTheRightMomentsAndTails) {
  Rng r(1, "n", "s");
  const int n = 200'000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond2 += std::fabs(x) > 2.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // kurtosis of a Gaussian
  // P(|X| > 2) = 0.0455; binomial standard error 4.7e-4.
  EXPECT_NEAR(static_cast<double>(beyond2) / n, 0.0455, 0.0025);
}

}  // namespace
}  // namespace tactus
