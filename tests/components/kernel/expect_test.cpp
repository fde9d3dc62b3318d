// `during` expectations with `stat`: the window's statistic (min, max, mean or the last sample)
// is bounded, not every sample; the samples are those a plain `during` takes.
#include <gtest/gtest.h>

#include "components/kernel/executor.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

// test.counter at 10 Hz for 1 s: k = 0, 1, ..., 9 at t = k / 10 s. In [0.2 s, 0.5 s] the
// samples are 2, 3, 4, 5: min 2, max 5, mean 3.5, final 5.
std::vector<ExpectResult> expects_of(const std::string& expect_list) {
  System sys = test::make_system(std::string(R"(run: {duration: 1 s}
instances:
  - {name: c, impl: test.counter, rate: 10 Hz}
expect:
)") + expect_list);
  return test::run_system(sys).expects;
}

TEST(StatExpectations, BoundTheStatisticOfTheWindow) {
  const auto r = expects_of(
      R"(  - {name: mean in, port: c.k, during: [0.2 s, 0.5 s], stat: mean, min: 3.5, max: 3.5}
  - {name: mean out, port: c.k, during: [0.2 s, 0.5 s], stat: mean, min: 3.6}
  - {name: min in, port: c.k, during: [0.2 s, 0.5 s], stat: min, min: 2}
  - {name: max out, port: c.k, during: [0.2 s, 0.5 s], stat: max, max: 4.9}
  - {name: final in, port: c.k, during: [0.2 s, 0.5 s], stat: final, min: 5, max: 5}
  - {name: every sample out, port: c.k, during: [0.2 s, 0.5 s], min: 2.5}
)");
  ASSERT_EQ(r.size(), 6u);
  const bool want[] = {true, false, true, false, true, false};
  for (size_t i = 0; i < r.size(); ++i)
    EXPECT_EQ(r[i].passed, want[i]) << r[i].name << ": " << r[i].detail;
  EXPECT_EQ(r[0].detail, "c.k mean = 3.5 over 4 samples in [0.2 s, 0.5 s], within [3.5, 3.5]");
  EXPECT_EQ(r[1].detail, "c.k mean = 3.5 over 4 samples in [0.2 s, 0.5 s], outside [3.6, inf]");
  // Without `stat` the same lower bound fails at the first sample below it.
  EXPECT_EQ(r[5].detail, "c.k = 2 at 0.2 s, outside [2.5, inf]");
}

TEST(StatExpectations, FailWithoutSamples) {
  const auto r = expects_of(R"(  - {port: c.k, during: [0.25 s, 0.29 s], stat: mean, min: 0}
)");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_EQ(r[0].detail, "c.k had no activation in [0.25 s, 0.29 s]");
}

TEST(StatExpectations, ACheckpointAndResumeGiveTheSameResult) {
  // The mean over [0 s, 0.9 s] is 4.5: sampled half before the checkpoint at 0.45 s.
  const std::string yaml = R"(run: {duration: 1 s}
instances:
  - {name: c, impl: test.counter, rate: 10 Hz}
expect:
  - {port: c.k, during: [0 s, 0.9 s], stat: mean, min: 4.5, max: 4.5}
)";
  System whole = test::make_system(yaml);
  const auto want = test::run_system(whole).expects;
  const auto got = test::resumed_run(yaml, Time{450'000'000}).expects;
  ASSERT_EQ(want.size(), 1u);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(want[0].passed) << want[0].detail;
  EXPECT_EQ(got[0].passed, want[0].passed);
  EXPECT_EQ(got[0].detail, want[0].detail);
}

}  // namespace
}  // namespace tactus
