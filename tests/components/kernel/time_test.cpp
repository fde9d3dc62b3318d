// Time, rates and the activation lattice: exact integers, no drift over an hour.
#include "components/kernel/time.h"

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

constexpr int64_t kHour_ns = 3600LL * 1'000'000'000LL;

TEST(Rate, NinetyHertzLatticeIsExactForAnHour) {
  const Rate r = Rate::hz(90);
  // Independent reference: floor(k * 1e9 / 90) computed directly in 64 bits.
  const int64_t n = r.first_at_or_after(Time{kHour_ns});
  EXPECT_EQ(n, 90 * 3600);
  for (int64_t k = 0; k < n; ++k) {
    ASSERT_EQ(r.activation(k).ns, k * 1'000'000'000LL / 90) << "k = " << k;
    if (k > 0) {
      const int64_t step = r.activation(k).ns - r.activation(k - 1).ns;
      ASSERT_TRUE(step == 11'111'111 || step == 11'111'112) << "k = " << k;
    }
  }
  // Whole seconds fall exactly on the lattice: no drift.
  for (int64_t s = 0; s <= 3600; ++s) ASSERT_EQ(r.activation(90 * s).ns, s * 1'000'000'000LL);
}

TEST(Rate, OneKilohertzAndNinetyHertzCoincideEveryTenthOfASecond) {
  const Rate a = Rate::hz(1000), b = Rate::hz(90);
  int64_t i = 0, j = 0, both = 0, union_count = 0;
  const Time end{kHour_ns};
  while (a.activation(i) < end || b.activation(j) < end) {
    const Time ta = a.activation(i), tb = b.activation(j);
    if (ta == tb) {
      ++both;
      EXPECT_EQ(ta.ns % 100'000'000, 0) << "coincidence off the 100 ms grid at " << ta.ns;
      ++i, ++j;
    } else if (ta < tb) {
      ++i;
    } else {
      ++j;
    }
    ++union_count;
  }
  EXPECT_EQ(i, 3'600'000);
  EXPECT_EQ(j, 324'000);
  // 90 k / 1e9 and 1000 m / 1e9 meet when k is a multiple of 9: every 100 ms.
  EXPECT_EQ(both, 36'000);
  EXPECT_EQ(union_count, 3'600'000 + 324'000 - 36'000);
}

TEST(Rate, SchedulerRunsAnHourAtNinetyHertzAndOneKilohertzWithoutDrift) {
  System sys = test::make_system(R"(
run: {duration: 3600 s}
instances:
  - {name: fast, impl: test.counter, rate: 1000 Hz}
  - {name: slow, impl: test.counter, rate: 90 Hz}
expect:
  - {port: slow.t_ns, at: 3599.99 s, value: 3599988888888}
  - {port: slow.k, at: 3599.99 s, value: 323999}
  - {port: fast.t_ns, at: 3599.9995 s, value: 3599999000000}
)");
  const auto r = test::run_system(sys);
  EXPECT_EQ(r.instants, 3'600'000u + 324'000u - 36'000u);
  for (const auto& e : r.expects) EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
}

TEST(Rate, ActivationAndInverseAgreeIncludingOffsetsAndRationalRates) {
  for (const Rate& r : {Rate(1000, 3), Rate(90, 1, Duration{2'500'000}), Rate(7, 11), Rate(120)}) {
    for (int64_t t :
         std::initializer_list<int64_t>{0, 1, 999'999, 2'500'000, 12'345'678'901, kHour_ns}) {
      const int64_t k = r.first_at_or_after(Time{t});
      EXPECT_GE(r.activation(k).ns, t) << r.to_string();
      if (k > 0) {
        EXPECT_LT(r.activation(k - 1).ns, t) << r.to_string();
      }
    }
  }
}

TEST(Rate, LargeIndicesUseExactWideArithmetic) {
  const Rate r = Rate::hz(90);
  const int64_t k = 200'000'000'000LL;  // k * 1e9 overflows 64 bits
  const __int128 expected = static_cast<__int128>(k) * 1'000'000'000 / 90;
  EXPECT_EQ(r.activation(k).ns, static_cast<int64_t>(expected));
}

TEST(Rate, ReducesAndPrints) {
  const Rate r(2000, 6, Duration{1'000'000});
  EXPECT_EQ(r.num(), 1000);
  EXPECT_EQ(r.den(), 3);
  EXPECT_EQ(r.to_string(), "1000/3 Hz + 0.001 s");
  EXPECT_THROW(Rate(0), std::invalid_argument);
  EXPECT_THROW(Rate(5, -1), std::invalid_argument);
}

TEST(ParseDuration, IsExact) {
  EXPECT_EQ(parse_duration("10 s").ns, 10'000'000'000);
  EXPECT_EQ(parse_duration("2.5 ms").ns, 2'500'000);
  EXPECT_EQ(parse_duration("250us").ns, 250'000);
  EXPECT_EQ(parse_duration("1.000000001 s").ns, 1'000'000'001);
  EXPECT_EQ(parse_duration("0.1 s").ns, 100'000'000);  // not 0.1 in binary floating point
  EXPECT_EQ(parse_duration("7 ns").ns, 7);
}

TEST(ParseDuration, RejectsWithAMessage) {
  auto msg = [](const char* s) {
    try {
      parse_duration(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(msg("10"),
            "expected a duration such as '10 s', '5 ms', '250 us' or '100 ns', got '10'");
  EXPECT_EQ(msg("1.5 ns"), "duration '1.5 ns' is not a whole number of nanoseconds");
  EXPECT_EQ(msg("x s"),
            "expected a duration such as '10 s', '5 ms', '250 us' or '100 ns', got 'x s'");
  EXPECT_EQ(msg("-1 s"),
            "expected a duration such as '10 s', '5 ms', '250 us' or '100 ns', got '-1 s'");
  // At most 10^9 s, so that no sum of a schedule's times can overflow int64.
  EXPECT_EQ(parse_duration("1000000000 s").ns, kMaxDuration.ns);
  EXPECT_EQ(msg("1000000000.000000001 s"),
            "duration '1000000000.000000001 s' is too long (at most 1000000000 s, about 31 "
            "years)");
}

TEST(ParseRate, IsExactAndRational) {
  EXPECT_EQ(parse_rate("90 Hz"), Rate(90));
  EXPECT_EQ(parse_rate("1000/3 Hz"), Rate(1000, 3));
  EXPECT_EQ(parse_rate("0.5 Hz"), Rate(1, 2));
  EXPECT_EQ(parse_rate("2 kHz"), Rate(2000));
  EXPECT_EQ(parse_rate("59.94 Hz"), Rate(5994, 100));
  EXPECT_THROW(parse_rate("90 Hertz"), std::invalid_argument);
  EXPECT_THROW(parse_rate("0 Hz"), std::invalid_argument);
  // From a period of 10^9 s up to 1 GHz (a period of 1 ns), both ends included.
  EXPECT_EQ(parse_rate("1000000 kHz"), Rate(1'000'000'000));
  EXPECT_EQ(parse_rate("1/1000000000 Hz"), Rate(1, 1'000'000'000));
  EXPECT_THROW(parse_rate("1000000001 Hz"), std::invalid_argument);
  EXPECT_THROW(parse_rate("1/1000000001 Hz"), std::invalid_argument);
}

TEST(FormatTime, IsExactDecimalSeconds) {
  EXPECT_EQ(format_time(Time{0}), "0 s");
  EXPECT_EQ(format_time(Time{1'500'000'000}), "1.5 s");
  EXPECT_EQ(format_time(Time{11'111'111}), "0.011111111 s");
  EXPECT_EQ(format_duration(Duration{-2'000'000}), "-0.002 s");
}

}  // namespace
}  // namespace tactus
