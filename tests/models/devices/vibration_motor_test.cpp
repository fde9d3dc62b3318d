// The ERM motor model and haptic.sim: the closed-form response of the linear 2nd-order system,
// exact stops at the activations, spin-down, quantisation, determinism and checkpoints.
#include "models/devices/vibration_motor.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"

namespace tactus::devices {
namespace {

// ω(t) of one motor at rest at t = 0 with V applied from then on, in closed form:
// x' = A x + B V with x = (i, ω); x(t) = x_ss + c₁ v₁ e^{λ₁t} + c₂ v₂ e^{λ₂t}, x(0) = 0.
double step_speed(const ErmParams& p, double volts, double t_s) {
  if (t_s <= 0) return 0;
  const double a11 = -p.R_ohm / p.L_H, a12 = -p.k_V_s_per_rad / p.L_H;
  const double a21 = p.k_V_s_per_rad / p.J_kg_m2, a22 = -p.b_N_m_s_per_rad / p.J_kg_m2;
  const double tr = a11 + a22, det = a11 * a22 - a12 * a21;
  const double fast = (tr - std::sqrt(tr * tr - 4 * det)) / 2;
  const double slow = det / fast;  // the product of the eigenvalues is det (no cancellation)
  // Steady state: A x_ss = −B V.
  const double b1 = -volts / p.L_H;
  const double i_ss = (b1 * a22) / det, w_ss = (-a21 * b1) / det;
  // Eigenvectors v = (−a12, a11 − λ); solve c₁ v₁ + c₂ v₂ = −x_ss.
  const double v1i = -a12, v1w = a11 - fast, v2i = -a12, v2w = a11 - slow;
  const double d = v1i * v2w - v2i * v1w;
  const double c1 = (-i_ss * v2w + w_ss * v2i) / d;
  const double c2 = (-w_ss * v1i + i_ss * v1w) / d;
  return w_ss + c1 * v1w * std::exp(fast * t_s) + c2 * v2w * std::exp(slow * t_s);
}

using Speeds = std::array<double, kActuators>;

template <class T>
const T& committed(const System& sys, const std::string& port) {
  return *static_cast<const T*>(sys.instances[0].component->find_output(port)->committed());
}

std::string haptic(const std::string& rate, const std::string& params,
                   const std::string& timeline) {
  return R"(run: {duration: 1 s}
instances:
  - {name: h, impl: haptic.sim, rate: )" +
         rate + ", params: {" + params + "}, defaults: {amplitude: [1, 0.5, 0.25, 0, 0.8, 2]}}\n" +
         timeline;
}

TEST(ErmMotor, DefaultsAreATypical10mmErm) {
  const ErmParams p;
  const double w = p.omega_rated_rad_s();
  EXPECT_NEAR(w / (2 * std::numbers::pi), 171.7, 0.1);  // Hz
  const double tau_m =
      p.J_kg_m2 * p.R_ohm / (p.R_ohm * p.b_N_m_s_per_rad + p.k_V_s_per_rad * p.k_V_s_per_rad);
  EXPECT_NEAR(tau_m, 0.0388, 0.0001);
  EXPECT_NEAR(step_speed(p, p.V_rated_V, 10.0), w, 1e-9 * w);
}

TEST(ErmMotor, QuantisesLikeTheAmplitudeByte) {
  EXPECT_EQ(quantise_amplitude(0.5), 128 / 255.0);
  EXPECT_EQ(quantise_amplitude(1.0), 1.0);
  EXPECT_EQ(quantise_amplitude(1.7), 1.0);
  EXPECT_EQ(quantise_amplitude(-0.2), 0.0);
  EXPECT_EQ(quantise_amplitude(std::nan("")), 0.0);
  EXPECT_EQ(quantise_amplitude(1.0 / 255 * 0.49), 0.0);
}

TEST(HapticSim, StepResponseMatchesTheClosedForm) {
  // Tolerance: 2e-6 of the rated speed (2.2e-3 rad/s) for CVODE, whose local tolerances are
  // rtol 1e-8, atol 1e-6 rad/s per 1 ms interval (over 1000 restarts the worst error seen is
  // 6.5e-4 rad/s with BDF and 1.3e-4 rad/s with Adams); 1e-12 of it for the exact step, which
  // differs from the closed form only by rounding, accumulated over the 1000 steps.
  const ErmParams p;
  const double w_rated = p.omega_rated_rad_s();
  const double a[6] = {1, 128 / 255.0, 64 / 255.0, 0, 204 / 255.0, 1};
  for (const char* method : {"exact", "bdf", "adams"}) {
    const double tolerance = std::string(method) == "exact" ? 1e-12 : 2e-6;
    System sys = test::make_system(haptic("1 kHz", std::string("method: ") + method, ""));
    Executor ex(sys, {"", "test", nullptr});
    ex.initialize();
    for (int64_t k = 0; k < 1000; ++k) {
      const Time t{k * 1'000'000};
      ex.run_until(t + Duration{1});
      const auto& w = committed<Speeds>(sys, "speed_rad_s");
      const auto& vib = committed<Amplitudes>(sys, "vibration");
      const auto& ack = committed<Amplitudes>(sys, "acknowledged");
      for (int m = 0; m < 6; ++m) {
        const double want = step_speed(p, a[m] * p.V_rated_V, t.to_seconds());
        ASSERT_NEAR(w[m], want, tolerance * w_rated)
            << method << " t = " << format_time(t) << " m " << m;
        ASSERT_EQ(vib[m], (w[m] / w_rated) * (w[m] / w_rated));
        ASSERT_EQ(ack[m], a[m]);
      }
    }
  }
}

TEST(HapticSim, SpinsDownAfterTheCommandGoesToZero) {
  // Full amplitude on (0, 0.3 s], then 0: by superposition ω(t) = ω_step(t) − ω_step(t − 0.3).
  const ErmParams p;
  const double w_rated = p.omega_rated_rad_s();
  System sys = test::make_system(haptic(
      "1 kHz", "", "timeline:\n  - {at: 0.3 s, set: h.amplitude, value: [0, 0, 0, 0, 0, 0]}\n"));
  Executor ex(sys, {"", "test", nullptr});
  ex.initialize();
  for (int64_t k = 0; k < 1000; ++k) {
    const Time t{k * 1'000'000};
    ex.run_until(t + Duration{1});
    const double ts = t.to_seconds();
    const double want = step_speed(p, p.V_rated_V, ts) - step_speed(p, p.V_rated_V, ts - 0.3);
    ASSERT_NEAR(committed<Speeds>(sys, "speed_rad_s")[0], want, 2e-6 * w_rated) << format_time(t);
  }
  // 0.7 s = 18 mechanical time constants after the switch: at rest to ~1e-8.
  EXPECT_LT(committed<Amplitudes>(sys, "vibration")[0], 1e-12);
}

TEST(HapticSim, StopsExactlyAtEachActivation) {
  // The same command sampled at 1 kHz and at 250 Hz: at the common instants (every 4 ms) the
  // speeds agree within the solver tolerance; an overshooting integrator would drift apart.
  const ErmParams p;
  System fast = test::make_system(haptic("1 kHz", "", "")),
         slow = test::make_system(haptic("250 Hz", "", ""));
  Executor ef(fast, {"", "test", nullptr}), es(slow, {"", "test", nullptr});
  ef.initialize();
  es.initialize();
  for (int64_t k = 0; k < 250; ++k) {
    const Time t{k * 4'000'000};
    ef.run_until(t + Duration{1});
    es.run_until(t + Duration{1});
    for (int m = 0; m < 6; ++m)
      ASSERT_NEAR(committed<Speeds>(fast, "speed_rad_s")[m],
                  committed<Speeds>(slow, "speed_rad_s")[m], 2e-6 * p.omega_rated_rad_s())
          << format_time(t);
  }
  // And the bank alone: one 12 ms interval against twelve 1 ms ones, and the exact step
  // against CVODE (BDF) from a state that is not at rest, within CVODE's tolerance.
  const double stall_A = p.V_rated_V / p.R_ohm;
  const std::array<double, kActuators> volts{3, 1.5, 0, 0.3, 2, 3};
  for (const auto method : {SolverOptions::Method::kExact, SolverOptions::Method::kBdf}) {
    SolverOptions o;
    o.method = method;
    ErmBank one(p, o), many(p, o);
    MotorState a{}, b{};
    one.advance(a, volts, 0.012);
    for (int i = 0; i < 12; ++i) many.advance(b, volts, 0.001);
    for (int s = 0; s < 12; ++s)
      EXPECT_NEAR(a[s], b[s], s % 2 ? 2e-6 * p.omega_rated_rad_s() : 1e-6 * stall_A) << s;
  }
  SolverOptions bdf;
  bdf.method = SolverOptions::Method::kBdf;
  ErmBank exact(p, {}), cvode(p, bdf);
  MotorState x{0.01, 300, 0.2, 900, 0, 50, 0.05, 0, 0.1, 1000, 0.3, 1079}, y = x;
  for (int i = 0; i < 50; ++i) {
    exact.advance(x, volts, 0.002);
    cvode.advance(y, volts, 0.002);
  }
  for (int s = 0; s < 12; ++s)
    EXPECT_NEAR(x[s], y[s], s % 2 ? 2e-6 * p.omega_rated_rad_s() : 1e-6 * stall_A) << s;
}

TEST(HapticSim, IsDeterministicAndResumesFromACheckpoint) {
  const std::string yaml = haptic("1 kHz", "", R"(timeline:
  - {at: 0.1 s, set: h.amplitude, value: [0.2, 0.9, 0, 1, 0.33, 0.5]}
  - {at: 0.45 s, set: h.amplitude, value: [0, 0.4, 1, 0, 0.7, 0]}
  - {at: 0.8 s, set: h.amplitude, value: [1, 1, 1, 1, 1, 1]}
)");
  System a = test::make_system(yaml), b = test::make_system(yaml);
  const auto whole = test::run_system(a);
  EXPECT_EQ(whole.digest, test::run_system(b).digest);
  for (const int64_t half_ms : {300, 450, 637}) {
    EXPECT_EQ(test::resumed_run(yaml, Time{half_ms * 1'000'000}).digest, whole.digest) << half_ms;
  }
}

TEST(HapticSim, RejectsBadParameters) {
  EXPECT_EQ(test::spec_error(haptic("1 kHz", "method: euler", "")),
            "test.yaml:3:63: instance 'h', parameter 'method': expected exact, bdf or adams, got "
            "'euler'");
  EXPECT_EQ(test::spec_error(haptic("1 kHz", "J_kg_m2: 0", "")),
            "test.yaml:3:64: instance 'h', parameter 'J_kg_m2': must be positive, got 0 — rotor "
            "and eccentric mass inertia");
}

}  // namespace
}  // namespace tactus::devices
