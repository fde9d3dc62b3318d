// glove.sim and tracker.sim against their specs: quantisation, lag, noise, update slots,
// Euler angles, range, determinism and checkpoints.
#include <cmath>
#include <numbers>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "components/devices/calibration.h"
#include "components/kernel/value.h"
#include "models/devices/postures.h"
#include "models/devices/tracker_model.h"
#include "tests/support/run_helpers.h"

namespace tactus::devices {
namespace {

template <class T>
const T& committed(const System& sys, const std::string& instance, const std::string& port) {
  const auto* out = sys.instances[sys.find(instance)].component->find_output(port);
  EXPECT_NE(out, nullptr) << instance << "." << port;
  return *static_cast<const T*>(out->committed());
}

// Runs `sys` instant by instant over the activations of `rate` before `end`, calling f(t).
template <class F>
void each_activation(System& sys, Rate rate, Time end, F f) {
  Executor ex(sys, {"", "test", nullptr});
  ex.initialize();
  for (int64_t k = 0; rate.activation(k) < end; ++k) {
    const Time t = rate.activation(k);
    ex.run_until(t + Duration{1});
    f(t);
  }
}

std::string list(const JointAngles& a) {
  std::string s = "[";
  for (int j = 0; j < kHandJoints; ++j) s += (j ? ", " : "") + format_number(a[j]);
  return s + "]";
}

TEST(GloveSim, WithoutNoiseOrLagTheCountsAreTheCalibrationsInverse) {
  for (const int sensors : {18, 22})
    for (const char* posture : {"power", "pinch", "relaxed"}) {
      System sys = test::make_system(R"(run: {duration: 0.1 s}
instances:
  - {name: user, impl: user.scripted, rate: 100 Hz, params: {keyframes: [{at: 0 s, posture: )" +
                                     std::string(posture) + R"(}]}}
  - {name: g, impl: glove.sim, rate: 100 Hz, params: {sensors: )" +
                                     std::to_string(sensors) + R"(, lag_s: 0, noise_counts: 0}}
connections: [user.hand_rad -> g.hand_rad]
)");
      const GloveCalibration cal(sensors, Hand::kRight);
      const JointAngles& hand = find_posture(posture)->rad;
      each_activation(sys, Rate::hz(100), Time{100'000'000}, [&](Time t) {
        const auto& raw = committed<std::vector<uint8_t>>(sys, "g", "raw_counts");
        const auto& angles = committed<std::vector<double>>(sys, "g", "angles_rad");
        ASSERT_EQ(raw, cal.counts(hand)) << posture << " " << sensors;
        ASSERT_EQ(angles.size(), static_cast<size_t>(sensors));
        for (int i = 0; i < sensors; ++i) {
          const int j = cal.sensor_joints()[i];
          EXPECT_NEAR(angles[i], hand[j], cal.map(i).gain_rad_per_count / 2 + 1e-12)
              << kGloveJointNames[j];
        }
        EXPECT_EQ(committed<int64_t>(sys, "g", "sample_time_ns"), t.ns);
        EXPECT_TRUE(committed<GloveStatus>(sys, "g", "status").connected);
        EXPECT_EQ(committed<Health>(sys, "g", "health").samples, t.ns / 10'000'000 + 1);
      });
    }
}

TEST(GloveSim, EighteenSensorsMeasureNoDip) {
  JointAngles hand{};
  hand[6] = 1.0;  // index DIP
  const std::string yaml = R"(run: {duration: 10 ms}
instances:
  - {name: g, impl: glove.sim, rate: 100 Hz, params: {sensors: SENSORS, noise_counts: 0},
     defaults: {hand_rad: )" +
                           list(hand) + "}}\n";
  auto run = [&](const std::string& n) {
    System sys = test::make_system(std::regex_replace(yaml, std::regex("SENSORS"), n));
    test::run_system(sys);
    return committed<std::vector<uint8_t>>(sys, "g", "raw_counts");
  };
  const auto r18 = run("18"), r22 = run("22");
  ASSERT_EQ(r18.size(), 18u);
  ASSERT_EQ(r22.size(), 22u);
  EXPECT_EQ(r22[6], 150);  // flexion default: 50 + 1.0 / 0.01
  for (const uint8_t c : r18) EXPECT_NE(c, 150);
}

TEST(GloveSim, LagStepResponseIsOneMinusExp) {
  // index_mcp steps 0 -> 1.2 rad at 0.1 s; lag 30 ms; 100 Hz. The update is exact for an input
  // held over (t_{k-1}, t_k], so the lagged angle at t >= t0 is 1.2 (1 − exp(−(t − t_before)/τ))
  // with t_before the activation before the step. The delivered angle is that value quantised:
  // within gain/2 = 0.005 rad of it.
  JointAngles step{};
  step[4] = 1.2;
  System sys = test::make_system(R"(run: {duration: 0.5 s}
instances:
  - {name: g, impl: glove.sim, rate: 100 Hz, params: {lag_s: 0.03, noise_counts: 0},
     defaults: {hand_rad: )" + list(JointAngles{}) +
                                 R"(}}
timeline:
  - {at: 0.1 s, set: g.hand_rad, value: )" +
                                 list(step) + "}\n");
  int checked = 0;
  each_activation(sys, Rate::hz(100), Time{500'000'000}, [&](Time t) {
    const double since_s = (t - Time{90'000'000}).to_seconds();
    const double want = t.ns < 100'000'000 ? 0.0 : 1.2 * (1 - std::exp(-since_s / 0.03));
    EXPECT_NEAR(committed<std::vector<double>>(sys, "g", "angles_rad")[4], want, 0.005 + 1e-12)
        << format_time(t);
    ++checked;
  });
  EXPECT_EQ(checked, 50);
}

TEST(GloveSim, NoiseHasItsSigmaAndIsDeterministicPerSeed) {
  // σ = 2 counts, then rounding: the delivered counts have σ² + 1/12 (Sheppard) and no bias.
  // 2000 samples × 18 sensors: the mean within 5σ/√n = 0.017 counts, σ within 2 %.
  const std::string yaml = R"(run: {duration: 20 s, seed: SEED}
instances:
  - {name: user, impl: user.scripted, rate: 100 Hz, params: {keyframes: [{at: 0 s, posture: power}]}}
  - {name: g, impl: glove.sim, rate: 100 Hz, params: {lag_s: 0, noise_counts: 2}}
connections: [user.hand_rad -> g.hand_rad]
)";
  auto schedule = [&](int seed) {
    return std::regex_replace(yaml, std::regex("SEED"), std::to_string(seed));
  };
  System sys = test::make_system(schedule(7));
  const GloveCalibration cal(18, Hand::kRight);
  const JointAngles& hand = find_posture("power")->rad;
  double sum = 0, sum2 = 0;
  int64_t n = 0;
  each_activation(sys, Rate::hz(100), Time{20'000'000'000}, [&](Time) {
    const auto& raw = committed<std::vector<uint8_t>>(sys, "g", "raw_counts");
    for (int i = 0; i < 18; ++i) {
      const double d = raw[i] - cal.raw(i, hand[cal.sensor_joints()[i]]);
      sum += d, sum2 += d * d, ++n;
    }
  });
  ASSERT_EQ(n, 2000 * 18);
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 5 * 2.0 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(sigma, std::sqrt(4.0 + 1.0 / 12), 0.02 * 2.0);
  System a = test::make_system(schedule(7)), b = test::make_system(schedule(7)),
         c = test::make_system(schedule(8));
  const auto ra = test::run_system(a), rb = test::run_system(b), rc = test::run_system(c);
  EXPECT_EQ(ra.digest, rb.digest);
  EXPECT_NE(ra.digest, rc.digest);
  EXPECT_EQ(ra.instance_digests[0], rc.instance_digests[0]);  // the user has no randomness
}

// A rotation matrix built from the three elementary rotations, independently of the code.
using Mat = std::array<std::array<double, 3>, 3>;
Mat mul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
Mat rz(double a) {
  return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}};
}
Mat ry(double a) {
  return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}};
}
Mat rx(double a) {
  return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}};
}
// The matrix of a unit quaternion, by rotating the basis vectors: v' = q v q*.
Mat of_quat(const Quat& q) {
  Mat m{};
  const Quat conj{q[0], -q[1], -q[2], -q[3]};
  for (int j = 0; j < 3; ++j) {
    Quat e{0, 0, 0, 0};
    e[1 + j] = 1;
    const Quat r = to_quat(to_eigen(q) * to_eigen(e) * to_eigen(conj));
    for (int i = 0; i < 3; ++i) m[i][j] = r[1 + i];
  }
  return m;
}

TEST(TrackerSim, EulerAnglesRebuildTheRotation) {
  Rng rng = Rng::with_key(42);
  for (int n = 0; n < 1000; ++n) {
    Quat q;
    for (double& c : q) c = rng.normal();
    q = to_quat(to_eigen(q).normalized());
    const auto [az, el, roll] = euler_from_quat(q, kTrackerEuler);
    ASSERT_LE(std::fabs(el), std::numbers::pi / 2);
    const Mat want = of_quat(q), got = mul(rz(az), mul(ry(el), rx(roll)));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ASSERT_NEAR(got[i][j], want[i][j], 1e-9) << n;
  }
  // A known case: azimuth 30°, elevation −20°, roll 45°.
  const Mat m = mul(rz(0.5236), mul(ry(-0.3491), rx(0.7854)));
  const Quat q = to_quat(quat_from_euler({0.5236, -0.3491, 0.7854}, kTrackerEuler));
  const Mat from_q = of_quat(q);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(from_q[i][j], m[i][j], 1e-12);
  const auto e = euler_from_quat(q, kTrackerEuler);
  EXPECT_NEAR(e[0], 0.5236, 1e-12);
  EXPECT_NEAR(e[1], -0.3491, 1e-12);
  EXPECT_NEAR(e[2], 0.7854, 1e-12);
}

std::string tracker(int stations, const std::string& rate, const std::string& extra = "") {
  return R"(run: {duration: 1 s}
instances:
  - {name: t, impl: tracker.sim, rate: )" +
         rate + ", params: {stations: " + std::to_string(stations) + ", noise_m: 0, noise_rad: 0" +
         extra + "}}\n";
}

TEST(TrackerSim, StationsShareTheUpdateSlotsRoundRobin) {
  const Rate slots = Rate::hz(120);
  for (const int stations : {1, 2}) {
    System sys = test::make_system(tracker(stations, "1 kHz"));
    std::vector<std::set<int64_t>> seen(stations);
    each_activation(sys, Rate::hz(1000), Time{1'000'000'000}, [&](Time t) {
      const int64_t last = slots.first_at_or_after(t + Duration{1}) - 1;
      for (int s = 0; s < stations; ++s) {
        const auto& out = committed<TrackerSample>(sys, "t", "station" + std::to_string(s + 1));
        // The latest slot j <= t with j = s (mod stations), or none yet.
        const int64_t mine = last < s ? -1 : last - (last - s) % stations;
        ASSERT_EQ(out.sample_time_ns, mine < 0 ? -1 : slots.activation(mine).ns)
            << format_time(t) << " station " << s + 1;
        if (mine >= 0) seen[s].insert(out.sample_time_ns);
      }
      const auto& h = committed<Health>(sys, "t", "health");
      EXPECT_EQ(h.samples, static_cast<uint64_t>(last + 1));
      EXPECT_EQ(h.age_ns, (t - slots.activation(last)).ns);
    });
    // 120 slots in [0, 1 s): 120 / stations samples per station.
    for (int s = 0; s < stations; ++s) EXPECT_EQ(seen[s].size(), 120u / stations) << stations;
  }
  // At the update rate every activation of a single station is a fresh sample taken now.
  System sys = test::make_system(tracker(1, "120 Hz"));
  each_activation(sys, slots, Time{1'000'000'000}, [&](Time t) {
    const auto& out = committed<TrackerSample>(sys, "t", "station1");
    ASSERT_EQ(out.sample_time_ns, t.ns);
    EXPECT_EQ(out.p_m, (std::array<double, 3>{0.35, 0, -0.15}));
    EXPECT_EQ(out.euler_rad, euler_from_quat(out.q, kTrackerEuler));
    EXPECT_EQ(out.error, ' ');
  });
}

TEST(TrackerSim, BeyondTheRangeTheSampleCarriesErrorX) {
  System sys = test::make_system(R"(run: {duration: 0.1 s}
instances:
  - {name: t, impl: tracker.sim, rate: 120 Hz, params: {stations: 2, noise_m: 0, range_m: 0.5},
     defaults: {pose2: [[0.3, 0.3, 0.3], [1, 0, 0, 0]]}}
timeline:
  - {at: 0.05 s, set: t.pose1, value: [[0.4, 0.2, -0.2], [1, 0, 0, 0]]}
)");
  each_activation(sys, Rate::hz(120), Time{100'000'000}, [&](Time t) {
    const auto& s1 = committed<TrackerSample>(sys, "t", "station1");
    const auto& s2 = committed<TrackerSample>(sys, "t", "station2");
    // station 1 (even slots): |p| = 0.38 m, then 0.49 m; station 2: 0.52 m from its first slot.
    EXPECT_EQ(s1.error, ' ') << format_time(t);
    if (t.ns > 0) {
      EXPECT_EQ(s2.error, 'x') << format_time(t);
      EXPECT_EQ(s2.p_m, (std::array<double, 3>{0.3, 0.3, 0.3}));  // delivered all the same
    }
  });
  System far = test::make_system(tracker(1, "120 Hz", ", range_m: 0.3"));
  test::run_system(far);
  EXPECT_EQ(committed<TrackerSample>(far, "t", "station1").error, 'x');
}

TEST(TrackerSim, NoiseHasItsSigmaInPositionAndOrientation) {
  // 6000 samples: each per-axis σ within 4 % (the standard error of σ is σ/√(2n) = 0.9 %).
  System sys = test::make_system(R"(run: {duration: 50 s}
instances:
  - {name: t, impl: tracker.sim, rate: 120 Hz, params: {noise_m: 0.001, noise_rad: 0.002},
     defaults: {pose1: [[0.2, 0.1, 0], [0.8, 0, 0.6, 0]]}}
)");
  const Quat truth{0.8, 0, 0.6, 0};
  std::array<double, 6> sum{}, sum2{};
  int n = 0;
  each_activation(sys, Rate::hz(120), Time{50'000'000'000}, [&](Time) {
    const auto& s = committed<TrackerSample>(sys, "t", "station1");
    const std::array<double, 3> p0{0.2, 0.1, 0};
    // The small rotation truth⁻¹ · measured, as a rotation vector ≈ 2 (x, y, z).
    const Quat d = to_quat(to_eigen(truth).conjugate() * to_eigen(s.q));
    const double sign = d[0] < 0 ? -1 : 1;
    for (int i = 0; i < 3; ++i) {
      const double e[2] = {s.p_m[i] - p0[i], 2 * sign * d[1 + i]};
      for (int k = 0; k < 2; ++k) sum[3 * k + i] += e[k], sum2[3 * k + i] += e[k] * e[k];
    }
    ++n;
  });
  ASSERT_EQ(n, 6000);
  for (int a = 0; a < 6; ++a) {
    const double sigma = a < 3 ? 0.001 : 0.002;
    const double mean = sum[a] / n;
    EXPECT_NEAR(mean, 0.0, 5 * sigma / std::sqrt(n)) << a;
    EXPECT_NEAR(std::sqrt(sum2[a] / n - mean * mean), sigma, 0.04 * sigma) << a;
  }
}

TEST(SensorModels, CheckpointResumeGivesTheSameDigest) {
  const std::string yaml = R"(run: {duration: 2 s, seed: 3}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        - {at: 0.2 s, posture: open}
        - {at: 1.2 s, posture: fist, wrist: {p_m: [0.4, 0.1, -0.1], rpy_rad: [0.2, 0.1, 1.0]}}
  - {name: g, impl: glove.sim, rate: 100 Hz, params: {sensors: 22, lag_s: 0.02}}
  - {name: t, impl: tracker.sim, rate: 1 kHz, params: {stations: 2}}
connections: [user.hand_rad -> g.hand_rad, user.wrist -> t.pose1]
)";
  System whole_sys = test::make_system(yaml);
  const auto whole = test::run_system(whole_sys);
  const auto resumed = test::resumed_run(yaml, Time{1'000'000'000});
  EXPECT_EQ(resumed.digest, whole.digest);
  EXPECT_EQ(resumed.instance_digests, whole.instance_digests);
}

}  // namespace
}  // namespace tactus::devices
