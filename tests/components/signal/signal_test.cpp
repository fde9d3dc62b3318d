// The demonstration components against analytic answers.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "components/kernel/trace.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

// Runs `yaml` with a trace and returns, per instant, the value of `port` (f64).
std::vector<std::pair<Time, double>> series(const std::string& yaml, const std::string& port) {
  System sys = test::make_system(yaml);
  const std::string trace = test::temp_path("s.trace");
  test::run_system(sys, trace);
  TraceReader r(trace);
  const int index = r.header().find(port);
  EXPECT_GE(index, 0) << port;
  std::vector<std::pair<Time, double>> out;
  TraceInstant in;
  while (r.next(in))
    for (const auto& [p, bytes] : in.values)
      if (static_cast<int>(p) == index) {
        ByteReader br(bytes);
        out.emplace_back(in.t, br.f64());
      }
  return out;
}

TEST(Lowpass, StepResponseIsExactlyOneMinusExp) {
  // The update is exact when the input is constant over the interval (t_{k-1}, t_k] that ends
  // at the activation reading it: a step seen first at t0 acts from the activation before it,
  // so y(t) = 1 - exp(-2π fc (t - t_before)) at every activation from t0 on.
  const auto y = series(R"(run: {duration: 1 s}
instances:
  - {name: f, impl: filter.lowpass, rate: 90 Hz, params: {cutoff_Hz: 3}, defaults: {u: 0}}
timeline:
  - {at: 0.2 s, set: f.u, value: 1}
)",
                        "f.y");
  ASSERT_EQ(y.size(), 90u);
  // The step reaches the filter at its first activation at or after 0.2 s.
  const Rate r = Rate::hz(90);
  const int64_t k0 = r.first_at_or_after(Time{200'000'000});
  const Time t0 = r.activation(k0), before_t0 = r.activation(k0 - 1);
  for (const auto& [t, v] : y) {
    const double since_s = (t - before_t0).to_seconds();
    const double expected = t < t0 ? 0.0 : 1.0 - std::exp(-2.0 * std::numbers::pi * 3.0 * since_s);
    ASSERT_NEAR(v, expected, 1e-12) << "t = " << format_time(t);
  }
}

TEST(Lowpass, AttenuatesASineByItsTransferFunction) {
  // Steady state of a 5 Hz sine through a 5 Hz first-order low-pass sampled at 10 kHz:
  // gain 1/sqrt(2) (-3 dB) up to the sampling error O(f/fs) = 5e-4.
  const auto y = series(R"(run: {duration: 2 s}
instances:
  - {name: s, impl: signal.sine, rate: 10 kHz, params: {frequency_Hz: 5}}
  - {name: f, impl: filter.lowpass, rate: 10 kHz, params: {cutoff_Hz: 5}}
connections: [s.y -> f.u]
)",
                        "f.y");
  double peak = 0;
  for (const auto& [t, v] : y)
    if (t.ns >= 1'000'000'000) peak = std::max(peak, std::fabs(v));
  EXPECT_NEAR(peak, 1.0 / std::sqrt(2.0), 2e-3);
}

TEST(Integrator, IntegratesAConstantExactlyAndLagsOneActivation) {
  const auto y = series(R"(run: {duration: 1 s}
instances:
  - {name: i, impl: filter.integrator, rate: 120 Hz, params: {initial: 0.5}, defaults: {u: 2}}
)",
                        "i.y");
  ASSERT_EQ(y.size(), 120u);
  for (const auto& [t, v] : y) ASSERT_NEAR(v, 0.5 + 2.0 * t.to_seconds(), 1e-12) << t.ns;
}

TEST(Sine, FollowsTheIntegerClock) {
  const auto y = series(R"(run: {duration: 1 s}
instances:
  - {name: s, impl: signal.sine, rate: 8 Hz, params: {amplitude: 2, frequency_Hz: 2, bias: 1}}
)",
                        "s.y");
  // At t = k/8 s, 2 Hz gives phases k π/2: 1 + 2 sin(k π / 2) = 1, 3, 1, -1, ...
  const double want[] = {1, 3, 1, -1, 1, 3, 1, -1};
  ASSERT_EQ(y.size(), 8u);
  for (size_t k = 0; k < 8; ++k) EXPECT_NEAR(y[k].second, want[k], 1e-14) << k;
}

TEST(Noise, HasItsMeanAndSigma) {
  const auto y = series(R"(run: {duration: 10 s}
instances:
  - {name: n, impl: signal.noise, rate: 5 kHz, params: {mean: 1, sigma: 0.5}}
)",
                        "n.y");
  ASSERT_EQ(y.size(), 50'000u);
  double sum = 0, sum2 = 0;
  for (const auto& [t, v] : y) sum += v, sum2 += v * v;
  const double mean = sum / 5e4, var = sum2 / 5e4 - mean * mean;
  EXPECT_NEAR(mean, 1.0, 5 * 0.5 / std::sqrt(5e4));
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.01);
}

TEST(Stats, MatchesStatisticsComputedFromTheTrace) {
  const char* yaml = R"(run: {duration: 1 s}
instances:
  - {name: n, impl: signal.noise, rate: 100 Hz}
  - {name: s, impl: sink.stats, rate: 100 Hz, params: {level: 1}}
connections: [n.y -> s.u]
)";
  const auto u = series(yaml, "n.y");
  const auto mean = series(yaml, "s.mean");
  const auto hi = series(yaml, "s.max");
  ASSERT_EQ(u.size(), 100u);
  double sum = 0, mx = -INFINITY;
  int crossings = 0;
  for (size_t i = 0; i < u.size(); ++i) {
    sum += u[i].second;
    mx = std::max(mx, u[i].second);
    if (i > 0 && u[i - 1].second < 1 && u[i].second >= 1) ++crossings;
    EXPECT_NEAR(mean[i].second, sum / static_cast<double>(i + 1), 1e-12);
    EXPECT_EQ(hi[i].second, mx);
  }
  System sys = test::make_system(yaml);
  const auto r = test::run_system(sys);
  EXPECT_EQ(static_cast<int>(r.events.size()), crossings);
  EXPECT_GT(crossings, 0);
}

}  // namespace
}  // namespace tactus
