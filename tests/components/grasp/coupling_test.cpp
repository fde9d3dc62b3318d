// grasp.coupling and its math (grasp/impedance.h): the rotation error, the implicit wrench
// against the backward-Euler equations it solves, the step response of a held body in a real
// physics.ode world against the damped oscillator (closed form, its discretisation and CVODE),
// the explicit stability rule, the release, a hand moving at a constant twist, and resuming
// from a checkpoint.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "components/grasp/impedance.h"
#include "components/kernel/elaborate.h"
#include "components/kernel/schedule.h"
#include "tests/support/device_support.h"
#include "tools/app/registry.h"

namespace tactus::test {
namespace {

using grasp::Mat3;
using physics::BodyState;

constexpr double kPi = 3.14159265358979323846;

Vec3 rotation_vector(const Quat& q) {
  return to_vec3(tactus::rotation_vector(to_eigen(q)));
}

Vec3 rotvec_deg(const Quat& q) {
  const Vec3 r = rotation_vector(q);
  return {r[0] * 180 / kPi, r[1] * 180 / kPi, r[2] * 180 / kPi};
}

Quat about(const Vec3& axis, double angle_rad) {
  const double s = std::sin(angle_rad / 2);
  return {std::cos(angle_rad / 2), axis[0] * s, axis[1] * s, axis[2] * s};
}

// --- the math --------------------------------------------------------------------------------

// Angles in degrees to 1e-12: the quaternion's components carry rounding of 1e-16, and the
// angle 2 atan2(s, w) amplifies it by at most 2 / (s² + w²) = 2.
TEST(CouplingMath, RotationVectorTakesTheShortestPath) {
  // 190° about z is −170° about z.
  const Vec3 r = rotvec_deg(about({0, 0, 1}, 190 * kPi / 180));
  EXPECT_NEAR(r[0], 0, 1e-12);
  EXPECT_NEAR(r[1], 0, 1e-12);
  EXPECT_NEAR(r[2], -170, 1e-12);
  // q and −q are the same rotation and give bit-identical vectors.
  for (const Quat& q : {about({0, 0, 1}, 190 * kPi / 180), about({0.6, 0, 0.8}, 2.0),
                        about({0, 1, 0}, -0.3), Quat{0, 0, 0, 1}, Quat{0, 0.6, -0.8, 0}}) {
    const Quat minus{-q[0], -q[1], -q[2], -q[3]};
    EXPECT_EQ(rotation_vector(q), rotation_vector(minus));
  }
  // A non-unit quaternion is normalised first.
  const Vec3 big = rotvec_deg({2 * std::cos(0.25), 0, 2 * std::sin(0.25), 0});
  EXPECT_NEAR(big[1], 0.5 * 180 / kPi, 1e-12);
}

// Small angles keep full relative precision (no 1 − cos cancellation): 1e-9 rad to 1e-15
// relative, and the identity gives exactly 0.
TEST(CouplingMath, RotationVectorOfSmallAnglesIsExact) {
  EXPECT_EQ(rotation_vector({1, 0, 0, 0}), (Vec3{0, 0, 0}));
  for (double a : {1e-9, -3e-7, 1e-4}) {
    const Vec3 r = rotation_vector(about({0, 0.6, 0.8}, a));
    EXPECT_NEAR(r[1], 0.6 * a, 1e-15 * std::abs(a)) << a;
    EXPECT_NEAR(r[2], 0.8 * a, 1e-15 * std::abs(a)) << a;
  }
}

// Exactly 180° (w = 0): the axis is chosen with its first non-zero component positive, so a
// half turn about −z is (0, 0, +π), and about (0, −0.6, 0.8) it is (0, 0.6, −0.8) π.
TEST(CouplingMath, RotationVectorOfAHalfTurnHasAFixedSign) {
  EXPECT_EQ(rotation_vector({0, 0, 0, -1}), (Vec3{0, 0, kPi}));
  EXPECT_EQ(rotation_vector({0, 0, 0, 1}), (Vec3{0, 0, kPi}));
  const Vec3 r = rotation_vector({0, 0, -0.6, 0.8});
  EXPECT_NEAR(r[1], 0.6 * kPi, 1e-15);
  EXPECT_NEAR(r[2], -0.8 * kPi, 1e-15);
}

// The implicit wrench satisfies the backward-Euler equations it was solved from, for an
// anisotropic, rotated inertia: F = k_T (d − h v₁) − c_T v₁ with v₁ = v + h (F/m + g), and
// τ = k_R (θ − h ω₁) − c_R ω₁ with ω₁ = ω + h J⁻¹ τ. Residuals to 1e-12 of the terms' size
// (the solve is a 3×3 Cholesky of a well-conditioned matrix).
TEST(CouplingMath, ImplicitWrenchSolvesTheBackwardEulerStep) {
  const grasp::Gains g{3e4, 40, 2.0, 0.05};
  grasp::Deviation e;
  e.d_m = {0.01, -0.02, 0.005};
  e.v_m_s = {0.3, 0.1, -0.2};
  e.theta_rad = {0.2, -0.1, 0.05};
  e.w_rad_s = {1.0, -2.0, 0.5};
  const double m = 0.3, h = 0.005;
  const Vec3 gravity{0, 0, -9.81};
  const Mat3 J =
      grasp::world_inertia({2e-4, 0, 0, 0, 5e-4, 0, 0, 0, 9e-4}, about({0.48, 0.6, 0.64}, 0.7));
  const physics::Wrench w = grasp::implicit_wrench(g, e, m, J, gravity, h);
  Eigen::Matrix3d Jm;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Jm(r, c) = J[3 * r + c];
  const Eigen::Vector3d tau(w.tau_N_m[0], w.tau_N_m[1], w.tau_N_m[2]);
  const Eigen::Vector3d w1 = to_eigen(e.w_rad_s) + h * Jm.inverse() * tau;
  for (int i = 0; i < 3; ++i) {
    const double v1 = e.v_m_s[i] + h * (w.f_N[i] / m + gravity[i]);
    const double F = g.k_T_N_m * (e.d_m[i] - h * v1) - g.c_T_N_s_m * v1;
    EXPECT_NEAR(w.f_N[i], F, 1e-12 * g.k_T_N_m * 0.02) << i;
    const double T = g.k_R_N_m_rad * (e.theta_rad[i] - h * w1[i]) - g.c_R_N_m_s_rad * w1[i];
    EXPECT_NEAR(w.tau_N_m[i], T, 1e-12 * g.k_R_N_m_rad) << i;
  }
}

// The explicit bound: at the largest stable stiffness the stability number is 4 (to
// rounding), and the default gains sit at 1.375 for a 0.2 kg cube of 6 cm at 5 ms.
TEST(CouplingMath, LargestStableStiffnessIsOnTheBound) {
  const double m = 0.2, h = 0.005, c = 25;
  const double k = grasp::largest_stable_stiffness(c, m, h);
  EXPECT_NEAR(k, 22000, 1e-9);
  EXPECT_NEAR(grasp::stability_number(k, c, m, h), 4, 1e-14);
  EXPECT_NEAR(grasp::stability_number(1000, 25, 0.2, h), 1.375, 1e-14);
  EXPECT_NEAR(grasp::stability_number(0.6, 0.015, 0.2 * 0.06 * 0.06 / 6, h), 1.375, 1e-12);
  EXPECT_LE(grasp::largest_stable_stiffness(2 * m / h, m, h), 0);
}

// --- in a schedule ---------------------------------------------------------------------------

// A hand moving at a constant twist: the wrist frame H at p0 + v t with orientation
// exp(ω t) q0 (ω in W), and the palm frame at a fixed pose in H. With `flip`, the palm's
// quaternion is negated at every odd activation (the same rotation).
class TwistHand final : public Component {
 public:
  explicit TwistHand(Config& cfg)
      : Component(cfg),
        p0_(vec3(cfg, "p0_m", "m", "wrist position at t = 0")),
        v_(vec3(cfg, "v_m_s", "m/s", "wrist velocity")),
        w_(vec3(cfg, "w_rad_s", "rad/s", "angular velocity")),
        palm_p_(vec3(cfg, "palm_p_m", "m", "palm origin in H")),
        palm_rot_(vec3(cfg, "palm_rotvec_rad", "rad", "palm orientation in H")),
        flip_(cfg.flag("flip", false, "negate the palm quaternion at odd activations")),
        palm_(this, {"palm", "", "W", "palm frame"}),
        wrist_(this, {"wrist", "", "W", "wrist frame"}),
        v_m_s_(this, {"v_m_s", "m/s", "W", "wrist velocity"}),
        w_rad_s_(this, {"w_rad_s", "rad/s", "W", "angular velocity"}) {}
  void evaluate(Context& ctx) override {
    const double t = ctx.now().to_seconds();
    const Eigen::Vector3d w(w_[0], w_[1], w_[2]), p = to_eigen(p0_) + t * to_eigen(v_);
    const Eigen::Quaterniond q_WH(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
    const Eigen::Vector3d r(palm_rot_[0], palm_rot_[1], palm_rot_[2]);
    const Eigen::Quaterniond q_HP(Eigen::AngleAxisd(r.norm(), r.normalized()));
    Eigen::Quaterniond q_WP = q_WH * q_HP;
    if (flip_ && ctx.activation() % 2 == 1) q_WP.coeffs() = -q_WP.coeffs();
    const Eigen::Vector3d p_WP = p + q_WH * to_eigen(palm_p_);
    wrist_.set({{p.x(), p.y(), p.z()}, {q_WH.w(), q_WH.x(), q_WH.y(), q_WH.z()}});
    palm_.set({{p_WP.x(), p_WP.y(), p_WP.z()}, {q_WP.w(), q_WP.x(), q_WP.y(), q_WP.z()}});
    v_m_s_.set(v_);
    w_rad_s_.set(w_);
  }

 private:
  static Vec3 vec3(Config& cfg, const char* name, const char* unit, const char* help) {
    const std::vector<double> v = cfg.numbers(name, {0, 0, 0}, unit, help);
    if (v.size() != 3) cfg.fail(name, "expected 3 numbers");
    return {v[0], v[1], v[2]};
  }
  Vec3 p0_, v_, w_, palm_p_, palm_rot_;
  bool flip_;
  Output<devices::Pose> palm_, wrist_;
  Output<std::array<double, 3>> v_m_s_, w_rad_s_;
};

const Registry& registry() {
  static const Registry reg = [] {
    Registry r = app::make_registry();
    r.add<TwistHand>("test.twist_hand", "tests/components/grasp/coupling_test.cpp",
                     "a hand moving at a constant twist");
    return r;
  }();
  return reg;
}

System build(const std::string& yaml) {
  return make_system(yaml, "coupling.yaml", registry());
}

std::string spec_error(const std::string& yaml) {
  return test::spec_error(yaml, "coupling.yaml", registry());
}

// A 6 cm cube of 0.2 kg (isotropic inertia 1.2e-4 kg m², so ODE's gyroscopic term vanishes)
// at (0, 0, 0.5), nothing to touch; a kinematic sphere and a ground plane far away.
std::string scene_file(bool gravity) {
  const std::string path = temp_path(gravity ? "gravity.yaml" : "zero_g.yaml");
  std::ofstream(path) << (gravity ? "" : "gravity_m_s2: [0, 0, 0]\n") << R"(bodies:
  - {name: box, shape: box, size_m: [0.06, 0.06, 0.06], mass_kg: 0.2, p_m: [0, 0, 0.5]}
  - {name: paddle, shape: sphere, radius_m: 0.01, kinematic: true, p_m: [5, 5, 5]}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], offset_m: -10}
)";
  return path;
}

// The world and the coupling, both at `step`, wired both ways; `rest` adds instances,
// defaults of the coupling's inputs, connections and a timeline.
std::string schedule(const std::string& scene, const std::string& step,
                     const std::string& couple_params, const std::string& rest) {
  return "run: {duration: 1 s}\n"
         "instances:\n"
         "  - name: world\n"
         "    impl: physics.ode\n"
         "    params: {scene: " +
         scene + ", step: " + step +
         ", sleep_steps: 0}\n"
         "  - name: couple\n"
         "    impl: grasp.coupling\n"
         "    params: {object: box, step: " +
         step + couple_params + ", scene: " + scene + "}\n" + rest;
}

// The coupling's inputs from schedule defaults: a fixed palm at an offset from the box,
// rotated, the wrist beside it, the hand at rest and the grasp held from the start. At
// 50 ms the palm moves by 2 cm along x, so the target does too.
std::string fixed_palm(double jump_m) {
  const std::string q = "0.9659258262890683, 0, 0.25881904510252074, 0";  // 30° about y
  return "    defaults:\n"
         "      grasp: [1, 0, 0, 0, 0]\n"
         "      palm: [0.04, 0.03, 0.58, " +
         q +
         "]\n"
         "      wrist: [0.1, 0.03, 0.6, " +
         q +
         "]\n"
         "      v_m_s: [0, 0, 0]\n"
         "      w_rad_s: [0, 0, 0]\n"
         "connections:\n"
         "  - world.box -> couple.object\n"
         "  - couple.wrench -> world.box_wrench\n"
         "timeline:\n"
         "  - {at: 50 ms, set: couple.palm, value: [" +
         std::to_string(0.04 + jump_m) + ", 0.03, 0.58, " + q + "]}\n";
}

constexpr double kJump_m = 0.02, kJumpAt_s = 0.05, kMass_kg = 0.2;

struct Response {
  std::vector<double> t_s, y_m, v_m_s;  // from the jump on: y = x − x_target
  double h_s = 0;
};

// Runs the 1-D step response and returns x − x_target from the jump on.
Response step_response(const std::string& step, double h_s, const std::string& params) {
  const std::string trace = temp_path("step.trace");
  System sys = build(schedule(scene_file(false), step, params, fixed_palm(kJump_m)));
  run_system(sys, trace);
  const TraceData d = read_trace(trace);
  const Series& box = d.ports.at("world.box");
  Response r;
  r.h_s = h_s;
  const double x_target = kJump_m;  // the box starts at x = 0, held at its place
  for (size_t n = 0; n < box.t.size(); ++n) {
    const double t = box.t[n].to_seconds() - kJumpAt_s;
    if (t < -1e-12) continue;
    const BodyState s = box.at<BodyState>(n);
    r.t_s.push_back(t);
    r.y_m.push_back(s.p_m[0] - x_target);
    r.v_m_s.push_back(s.v_m_s[0]);
  }
  return r;
}

// m ÿ + c ẏ + k y = 0 in closed form, underdamped, from y(0) = y0, ẏ(0) = v0.
double damped(double t, double m, double k, double c, double y0, double v0) {
  const double w0 = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m));
  const double a = zeta * w0, wd = w0 * std::sqrt(1 - zeta * zeta);
  return std::exp(-a * t) * (y0 * std::cos(wd * t) + (v0 + a * y0) / wd * std::sin(wd * t));
}

struct Oscillator {
  double m, k, c;
};

int oscillator_rhs(sunrealtype, N_Vector y, N_Vector dy, void* data) {
  const auto& o = *static_cast<const Oscillator*>(data);
  const double* x = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(dy);
  d[0] = x[1];
  d[1] = -(o.k * x[0] + o.c * x[1]) / o.m;
  return 0;
}

// The same ODE by CVODE (Adams, rtol 1e-12, atol 1e-15 m and m/s) at the given times.
std::vector<double> cvode_response(Oscillator o, double y0, const std::vector<double>& t_s) {
  SUNContext ctx = nullptr;
  EXPECT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  N_Vector y = N_VNew_Serial(2, ctx);
  NV_Ith_S(y, 0) = y0;
  NV_Ith_S(y, 1) = 0;
  SUNMatrix A = SUNDenseMatrix(2, 2, ctx);
  SUNLinearSolver ls = SUNLinSol_Dense(y, A, ctx);
  void* mem = CVodeCreate(CV_ADAMS, ctx);
  EXPECT_EQ(CVodeInit(mem, oscillator_rhs, 0.0, y), 0);
  EXPECT_EQ(CVodeSetUserData(mem, &o), 0);
  EXPECT_EQ(CVodeSStolerances(mem, 1e-12, 1e-15), 0);
  EXPECT_EQ(CVodeSetLinearSolver(mem, ls, A), 0);
  EXPECT_EQ(CVodeSetMaxNumSteps(mem, 1000000), 0);
  std::vector<double> out;
  for (double t : t_s) {
    sunrealtype reached = 0;
    if (t > 0) {
      EXPECT_GE(CVode(mem, t, y, &reached, CV_NORMAL), 0);
    }
    out.push_back(NV_Ith_S(y, 0));
  }
  CVodeFree(&mem);
  SUNLinSolFree(ls);
  SUNMatDestroy(A);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return out;
}

// Underdamped test gains: ω₀ = 31.6 rad/s, ζ = 0.158, ω₀ h = 0.158 at 5 ms.
constexpr double kK = 200, kC = 2;
const std::string kUnderdamped = ", k_T_N_m: 200, c_T_N_s_m: 2";

// The box, pulled 2 cm along x by the explicit spring in zero gravity from rest, with
// ω₀ = 31.6 rad/s and ζ = 0.158, compared over 0.95 s with:
//  - the exact recurrence of ODE's semi-implicit Euler and equation 7, to 1e-12 m (measured
//    1.5e-17 m: the world computes v += (h/m) F, the recurrence v += h F/m);
//  - the closed form of m ÿ = −k y − c ẏ, and CVODE (Adams, rtol 1e-12) on the same ODE as
//    a reference for it: the two agree to 1e-11 m (measured 3e-14 m);
//  - the discretisation error, derived: the recurrence is
//      y₊ − 2y + y₋ = −h² ω₀² y − 2ζω₀ h (y − y₋),
//    whose damping term sees the velocity h/2 late, so to O(h²) its solution is that of the
//    modified oscillator (m − c h/2) ÿ + c ẏ + k y = 0 from y(0) = −Δ and
//    ẏ(0) = (h/2) ÿ(0) = h ω₀² Δ/2 (the discrete y₋₁ = y₀ of a body at rest). The world stays
//    within 1e-4 m of the modified closed form at 5 ms and within 1e-6 m at 0.5 ms (measured
//    7.0e-5 and 6.7e-7 m: second order), so it is within the derived O(h) term (the largest
//    gap between the modified and plain closed forms: 1.51 mm at 5 ms, 7.5 % of the jump)
//    plus that remainder of the plain one (measured 1.56 mm). Between the two steps this
//    error falls tenfold (measured 10.2), as a first-order method's must.
TEST(Coupling, ExplicitStepResponseIsTheDiscretisedDampedOscillator) {
  double error_at[2] = {0, 0};
  int which = 0;
  for (const auto& [step, h, remainder_m] :
       {std::tuple{"5 ms", 0.005, 1e-4}, std::tuple{"0.5 ms", 0.0005, 1e-6}}) {
    const Response r = step_response(step, h, kUnderdamped);
    ASSERT_GT(r.t_s.size(), 100u);
    // The recurrence, from the world's own state at the jump.
    double y = r.y_m[0], v = r.v_m_s[0], worst_recurrence = 0;
    EXPECT_EQ(y, -kJump_m);
    for (size_t n = 0; n < r.t_s.size(); ++n) {
      worst_recurrence = std::max(worst_recurrence, std::abs(r.y_m[n] - y));
      const double F = -kK * y - kC * v;
      v += h * F / kMass_kg;
      y += h * v;
    }
    EXPECT_LT(worst_recurrence, 1e-12) << step;
    const double w0_2 = kK / kMass_kg;
    double worst_plain = 0, worst_modified = 0, lead = 0;
    for (size_t n = 0; n < r.t_s.size(); ++n) {
      const double t = r.t_s[n];
      const double plain = damped(t, kMass_kg, kK, kC, -kJump_m, 0);
      const double modified =
          damped(t, kMass_kg - kC * h / 2, kK, kC, -kJump_m, h * w0_2 * kJump_m / 2);
      worst_plain = std::max(worst_plain, std::abs(r.y_m[n] - plain));
      worst_modified = std::max(worst_modified, std::abs(r.y_m[n] - modified));
      lead = std::max(lead, std::abs(modified - plain));
    }
    EXPECT_LT(worst_modified, remainder_m) << step;
    EXPECT_LT(worst_plain, lead + remainder_m) << step;
    error_at[which++] = worst_plain;
    if (h == 0.005) {
      const std::vector<double> cv = cvode_response({kMass_kg, kK, kC}, -kJump_m, r.t_s);
      double worst_cvode = 0;
      for (size_t n = 0; n < r.t_s.size(); ++n)
        worst_cvode = std::max(worst_cvode,
                               std::abs(cv[n] - damped(r.t_s[n], kMass_kg, kK, kC, -kJump_m, 0)));
      EXPECT_LT(worst_cvode, 1e-11);
    }
  }
  EXPECT_NEAR(error_at[0] / error_at[1], 10, 1);
}

// The backward-Euler recurrence v₁ = v + (h/m) F, y₁ = y + h v₁ with
// F = (−k y − (c + h k) v)/(1 + h c/m + h² k/m), to 1e-12 m as above.
double worst_implicit_gap(const Response& r, double k, double c) {
  const double h = r.h_s, m = kMass_kg;
  double y = r.y_m[0], v = r.v_m_s[0], worst = 0;
  for (size_t n = 0; n < r.t_s.size(); ++n) {
    worst = std::max(worst, std::abs(r.y_m[n] - y));
    const double F = (-k * y - (c + h * k) * v) / (1 + h * c / m + h * h * k / m);
    v += h * F / m;
    y += h * v;
  }
  return worst;
}

TEST(Coupling, ImplicitStepResponseIsBackwardEuler) {
  const Response r = step_response("5 ms", 0.005, kUnderdamped + ", integration: implicit");
  EXPECT_LT(worst_implicit_gap(r, kK, kC), 1e-12);
}

// h² k/m + 2 h c/m = 5 ≥ 4: the explicit form is refused with the largest stable stiffness
// for this damping, (4 m − 2 h c)/h² = 22000 N/m; damping alone beyond 2m/h = 80 N s/m has no
// stable stiffness; the rotation is checked with the smallest principal moment,
// m s²/6 = 1.2e-4 kg m² (largest stable k_R (4 I − 2 h c_R)/h² = 13.2 N m/rad).
TEST(Coupling, UnstableExplicitGainsAreRefused) {
  const std::string scene = scene_file(false);
  const auto error = [&](const std::string& params) {
    return spec_error(schedule(scene, "5 ms", params, fixed_palm(kJump_m)));
  };
  const std::string fix = "; or use `integration: implicit`, stable for any gains";
  EXPECT_EQ(error(", k_T_N_m: 30000"),
            "coupling.yaml:8:48: instance 'couple', parameter 'k_T_N_m': explicit integration "
            "is unstable for 'box' (m = 0.2 kg) at step 0.005 s: h²k/m + 2hc/m = 5 must be "
            "below 4; with c_T_N_s_m 25, k_T_N_m must be below 22000 N/m" +
                fix);
  EXPECT_EQ(error(", c_T_N_s_m: 90"),
            "coupling.yaml:8:50: instance 'couple', parameter 'c_T_N_s_m': explicit integration "
            "is unstable for 'box' (m = 0.2 kg) at step 0.005 s: h²k/m + 2hc/m = 4.625 must be "
            "below 4; c_T_N_s_m alone must be below 2m/h = 80 N s/m" +
                fix);
  EXPECT_EQ(error(", k_R_N_m_rad: 20"),
            "coupling.yaml:8:52: instance 'couple', parameter 'k_R_N_m_rad': explicit "
            "integration is unstable for 'box' (smallest principal moment I = 0.00012 kg m^2) "
            "at step 0.005 s: h²k/I + 2hc/I = 5.417 must be below 4; with c_R_N_m_s_rad 0.015, "
            "k_R_N_m_rad must be below 13.2 N m/rad" +
                fix);
  EXPECT_NE(error(", k_R_N_m_rad: 13.2"), "");  // on the bound: unstable
  EXPECT_EQ(error(", k_R_N_m_rad: 13.19"), "");
  EXPECT_EQ(error(", k_T_N_m: 30000, integration: implicit"), "");
}

// The same gain under `implicit` stays bounded: with c = 0 and k = 1e5 N/m (h² k/m = 12.5,
// three times the explicit bound) the energy ½ m v² + ½ k y² never grows from one step to the
// next (to 1e-12 relative, rounding), and the response is still the backward-Euler recurrence.
TEST(Coupling, ImplicitIntegrationStaysBoundedAtAnyGain) {
  const double k = 1e5;
  const Response r =
      step_response("5 ms", 0.005, ", k_T_N_m: 1e5, c_T_N_s_m: 0, integration: implicit");
  EXPECT_LT(worst_implicit_gap(r, k, 0), 1e-12);
  double last = INFINITY;
  for (size_t n = 0; n < r.t_s.size(); ++n) {
    const double E = 0.5 * kMass_kg * r.v_m_s[n] * r.v_m_s[n] + 0.5 * k * r.y_m[n] * r.y_m[n];
    EXPECT_LE(E, last * (1 + 1e-12)) << n;
    EXPECT_LE(std::abs(r.y_m[n]), kJump_m * (1 + 1e-12)) << n;
    last = E;
  }
}

// Without gravity compensation a held box at rest sags by m g/k = 1.962 mm below its place,
// in both forms: it is a fixed point of ODE's step with either wrench (the implicit one
// predicts the step's gravity too). After 1 s of settling, to 1e-12 m.
TEST(Coupling, AHeldBodySagsByItsWeightOverTheStiffness) {
  for (const char* integration : {"explicit", "implicit"}) {
    const std::string trace = temp_path("sag.trace");
    System sys = build(schedule(scene_file(true), "5 ms",
                                std::string(", integration: ") + integration, fixed_palm(0)));
    run_system(sys, trace);
    const TraceData d = read_trace(trace);
    const size_t last = d.ports.at("world.box").t.size() - 1;
    const BodyState O = d.ports.at("world.box").at<BodyState>(last);
    const BodyState T = d.ports.at("couple.target").at<BodyState>(last);
    EXPECT_NEAR(T.p_m[0] - O.p_m[0], 0, 1e-12) << integration;
    EXPECT_NEAR(T.p_m[1] - O.p_m[1], 0, 1e-12) << integration;
    EXPECT_NEAR(T.p_m[2] - O.p_m[2], kMass_kg * 9.81 / 1000, 1e-12) << integration;
  }
}

TEST(Coupling, BadParametersNameTheirPlace) {
  const std::string scene = scene_file(false);
  const auto error = [&](const std::string& object, const std::string& params = "") {
    std::string s = schedule(scene, "5 ms", params, fixed_palm(kJump_m));
    s.replace(s.find("object: box"), 11, object);
    return spec_error(s);
  };
  const std::string at = "coupling.yaml:8:22: instance 'couple', parameter 'object': ";
  EXPECT_EQ(error("object: bx"),
            at + "'bx' is not a body of " + scene + "; did you mean 'box'? (dynamic bodies: box)");
  EXPECT_EQ(error("object: paddle"), at + "'paddle' is a kinematic body in " + scene +
                                         ", which no wrench moves (dynamic bodies: box)");
  EXPECT_EQ(error("object: ground"), at + "'ground' is static geometry in " + scene +
                                         ", which no wrench moves (dynamic bodies: box)");
  EXPECT_EQ(error("object: ''"), at + "required: the name of the body this instance holds");
  EXPECT_EQ(error("object: box", ", integration: backward"),
            "coupling.yaml:8:52: instance 'couple', parameter 'integration': expected explicit "
            "or implicit, got 'backward'");
  EXPECT_EQ(error("object: box", ", k_T_N_m: -1, integration: implicit"),
            "coupling.yaml:8:48: instance 'couple', parameter 'k_T_N_m': must not be negative, "
            "got -1 — translational stiffness");
  EXPECT_EQ(error("object: box", ", c_R_N_m_s_rad: -0.5"),
            "coupling.yaml:8:54: instance 'couple', parameter 'c_R_N_m_s_rad': must not be "
            "negative, got -0.5 — rotational damping");
}

// A coupling at another rate than 1/step is rejected before the run; an offset is allowed.
TEST(Coupling, ARateOtherThanOnePerStepIsRejected) {
  std::string s = schedule(scene_file(false), "5 ms", "", fixed_palm(kJump_m));
  const std::string impl = "    impl: grasp.coupling\n";
  s.replace(s.find(impl), impl.size(), impl + "    rate: 100 Hz\n");
  EXPECT_EQ(spec_error(s),
            "coupling.yaml:8:11: instance 'couple' (grasp.coupling): rate 100 Hz differs from "
            "200 Hz, the rate of its step 0.005 s; leave `rate:` out (it follows `step`), or set "
            "`step: 0.01 s` for 100 Hz");
  s.replace(s.find("rate: 100 Hz"), 12, "rate: 200 Hz\n    offset: 5 ms");
  EXPECT_EQ(spec_error(s), "");
}

// The hand of the tests below: the wrist moving at v = (0.2, −0.1, 0.15) m/s and turning at
// ω = (0.5, −1, 1.5) rad/s (1.87 rad/s), the palm 7 cm from it, turned; the box is held from
// the start (it starts at rest, the hand does not: a transient that decays as e^(−ζω₀ t),
// ζω₀ = 62.5 /s). `timeline` may release and regrab it.
std::string twist_hand(bool flip, const std::string& timeline) {
  return std::string(
             "  - name: hand\n"
             "    impl: test.twist_hand\n"
             "    rate: 200 Hz\n"
             "    params: {p0_m: [-0.05, 0.02, 0.55], v_m_s: [0.2, -0.1, 0.15],\n"
             "             w_rad_s: [0.5, -1, 1.5], palm_p_m: [0.03, 0.05, -0.04],\n"
             "             palm_rotvec_rad: [0.2, 0.4, -0.3], flip: ") +
         (flip ? "true" : "false") +
         "}\n"
         "    defaults: {grasp: [1, 0, 0, 0, 0]}\n"
         "connections:\n"
         "  - world.box -> couple.object\n"
         "  - couple.wrench -> world.box_wrench\n"
         "  - hand.palm -> couple.palm\n"
         "  - hand.wrist -> couple.wrist\n"
         "  - hand.v_m_s -> couple.v_m_s\n"
         "  - hand.w_rad_s -> couple.w_rad_s\n" +
         timeline;
}

// The hand's defaults go on the coupling, which twist_hand() lists after the hand.
std::string moving_schedule(bool gravity, bool flip, const std::string& timeline) {
  std::string s = schedule(scene_file(gravity), "5 ms", "", twist_hand(flip, timeline));
  const std::string defaults = "    defaults: {grasp: [1, 0, 0, 0, 0]}\n";
  s.erase(s.find(defaults), defaults.size());
  s.insert(s.find("  - name: hand\n"), defaults);
  return s;
}

TraceData run_trace(const std::string& yaml, const std::string& name) {
  const std::string trace = temp_path(name);
  System sys = build(yaml);
  run_system(sys, trace);
  return read_trace(trace);
}

Eigen::Vector3d ev(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

// Released at 400 ms under gravity: after the release step the box moves with the hand's
// velocity at its centre of mass at the release instant, v + ω × (p_O − p_wrist), and turns
// with ω, both to 1e-12 (m/s, rad/s): ODE's update v + (h/m)(F + m g) undoes F's
// m (v_h − v_O)/h − m g to rounding, and the cube's isotropic inertia leaves no gyroscopic
// term. From then on no wrench: the box falls freely, v gaining h g per step (to 1e-14 m/s).
TEST(Coupling, AReleasedBodyLeavesWithTheHandsVelocity) {
  const TraceData d = run_trace(
      moving_schedule(true, false,
                      "timeline:\n  - {at: 400 ms, set: couple.grasp, value: [0, 0, 0, 0, 0]}\n"),
      "release.trace");
  const Series& box = d.ports.at("world.box");
  const Series& wrench = d.ports.at("couple.wrench");
  const size_t r = 80;  // 400 ms
  ASSERT_EQ(box.t[r].ns, 400'000'000);
  const BodyState O = box.at<BodyState>(r);
  const Eigen::Vector3d w = ev(d.ports.at("hand.w_rad_s").at<Vec3>(r));
  const Eigen::Vector3d v_h =
      ev(d.ports.at("hand.v_m_s").at<Vec3>(r)) +
      w.cross(ev(O.p_m) - ev(d.ports.at("hand.wrist").at<devices::Pose>(r).p_m));
  const BodyState after = box.at<BodyState>(r + 1);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(after.v_m_s[i], v_h[i], 1e-12) << i;
    EXPECT_NEAR(after.w_rad_s[i], w[i], 1e-12) << i;
  }
  // Held just before, the box moved with the hand too, up to the spring's lag: its velocity
  // is the hand's at the target, which sits m g/k = 2 mm above it, so |ω| m g/k = 3.7 mm/s
  // apart from v_h (measured 1.6 mm/s: the centripetal terms point partly the other way).
  EXPECT_LT((ev(O.v_m_s) - v_h).norm(), w.norm() * 0.2 * 9.81 / 1000);
  const BodyState T = d.ports.at("couple.target").at<BodyState>(r);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(T.v_m_s[i], v_h[i], 1e-15);  // the target of the release step
    EXPECT_EQ(T.w_rad_s[i], w[i]);
  }
  for (size_t n = r + 1; n < box.t.size(); ++n) {
    const physics::Wrench F = wrench.at<physics::Wrench>(n);
    EXPECT_EQ(F.f_N, (Vec3{0, 0, 0})) << n;
    EXPECT_EQ(F.tau_N_m, (Vec3{0, 0, 0})) << n;
    if (n + 1 == box.t.size()) break;
    EXPECT_NEAR(box.at<BodyState>(n + 1).v_m_s[2], box.at<BodyState>(n).v_m_s[2] - 0.005 * 9.81,
                1e-14)
        << n;
  }
}

// Held in a hand that moves and turns at a constant twist, under gravity. The target keeps
// the pose the box had in the palm at the grasp (to 1e-12 m and 1e-12 in the quaternion).
// After the transient (t ≥ 0.3 s, when it is e^(−19) of its start) the box follows at a
// d = p_T − p_O derived from the error recurrence of ODE's step: with the target's
// acceleration a_T = ω × (ω × (p_T − p_wrist)), which turns with the hand (ȧ_T = ω × a_T),
//   u₊ = u + h a_T − h (k d + c u)/m − h g     (u = v_T − v_O)
//   d₊ = d + h u₊ − h² a_T/2                   (x₊ = x + h v₊ against the target's arc)
// so at steady state u = h a_T/2 and, to first order in the slow turn,
//   d = (m/k)(a_T − g) − (c h/2k) a_T − (c m/k²) ω × a_T
// (the sag m g/k = 1.96 mm; the centripetal part m|a_T|/k ≈ 5e-5 m, the lag of the
// end-of-step velocity c h/2m = 31 % of it, the damper's phase c|ω|/k = 4.7 %). What is
// left are products of those ratios, ≈ 1.5 % of 5e-5 m (measured 7.9e-7 m): bound 2e-6 m.
// The rotation error comes from ODE's quaternion update, which turns by 2 atan(h|ω|/2)
// instead of h|ω| per step: the damper makes up the missing h²|ω|³/12 rad/s at
// θ = (c_R/k_R) h²|ω|³/12 = 3.4e-7 rad (measured to 1 %; checked to 10 %).
TEST(Coupling, AHeldBodyFollowsTheHandAtItsFrozenOffset) {
  const TraceData d = run_trace(moving_schedule(true, false, ""), "follow.trace");
  const Series& box = d.ports.at("world.box");
  const Series& palm = d.ports.at("hand.palm");
  const Series& target = d.ports.at("couple.target");
  const Series& wrist = d.ports.at("hand.wrist");
  const Series& error = d.ports.at("couple.error");
  const auto in_palm = [](const devices::Pose& P, const Vec3& p, const Quat& q) {
    const Eigen::Quaterniond q_WP(P.q[0], P.q[1], P.q[2], P.q[3]);
    const Eigen::Vector3d p_PO = q_WP.conjugate() * (ev(p) - ev(P.p_m));
    Eigen::Quaterniond q_PO = q_WP.conjugate() * to_eigen(q);
    if (q_PO.w() < 0) q_PO.coeffs() = -q_PO.coeffs();
    return std::pair{p_PO, q_PO};
  };
  const BodyState O0 = box.at<BodyState>(0);
  const auto [p_PO, q_PO] = in_palm(palm.at<devices::Pose>(0), O0.p_m, O0.q);
  const double m = 0.2, k = 1000, c = 25, h = 0.005;
  const Eigen::Vector3d g(0, 0, -9.81);
  double worst_d = 0, worst_theta = 0;
  for (size_t n = 0; n < box.t.size(); ++n) {
    const BodyState T = target.at<BodyState>(n);
    const auto [p, q] = in_palm(palm.at<devices::Pose>(n), T.p_m, T.q);
    EXPECT_LT((p - p_PO).norm(), 1e-12) << n;
    EXPECT_LT((q.coeffs() - q_PO.coeffs()).norm(), 1e-12) << n;
    if (box.t[n].to_seconds() < 0.3) continue;
    const BodyState O = box.at<BodyState>(n);
    const Eigen::Vector3d w = ev(T.w_rad_s);
    const Eigen::Vector3d a_T = w.cross(w.cross(ev(T.p_m) - ev(wrist.at<devices::Pose>(n).p_m)));
    const Eigen::Vector3d predicted =
        m / k * (a_T - g) - c * h / (2 * k) * a_T - c * m / (k * k) * w.cross(a_T);
    worst_d = std::max(worst_d, (ev(T.p_m) - ev(O.p_m) - predicted).norm());
    worst_theta = std::max(worst_theta, error.at<std::array<double, 2>>(n)[1]);
  }
  EXPECT_LT(worst_d, 2e-6);
  const double w3 = std::pow(Eigen::Vector3d(0.5, -1, 1.5).norm(), 3);
  const double theta = 0.015 / 0.6 * h * h * w3 / 12;
  EXPECT_NEAR(worst_theta, theta, 0.1 * theta);
}

// The palm's quaternion negated at every other step is the same rotation: the box moves bit
// for bit as before.
TEST(Coupling, TheSignOfThePalmQuaternionChangesNothing) {
  const TraceData a = run_trace(moving_schedule(true, false, ""), "plain.trace");
  const TraceData b = run_trace(moving_schedule(true, true, ""), "flipped.trace");
  const Series &pa = a.ports.at("hand.palm"), &pb = b.ports.at("hand.palm");
  EXPECT_EQ(pa.at<devices::Pose>(1).q[0], -pb.at<devices::Pose>(1).q[0]);
  for (const char* port : {"world.box", "couple.wrench"})
    EXPECT_EQ(a.ports.at(port).bytes, b.ports.at(port).bytes) << port;
}

// Checkpoints while held, at the release instant and while released resume to the same
// digest as the uninterrupted run, which releases at 400 ms and grasps again at 600 ms.
TEST(Coupling, ResumesFromACheckpointBitForBit) {
  const std::string yaml =
      moving_schedule(true, false,
                      "timeline:\n  - {at: 400 ms, set: couple.grasp, value: [0, 0, 0, 0, 0]}\n"
                      "  - {at: 600 ms, set: couple.grasp, value: [1, 0, 0, 0, 0]}\n");
  System sys = build(yaml);
  const RunResult whole = run_system(sys);
  for (int64_t split_ms : {300, 400, 405, 500, 600, 605})
    EXPECT_EQ(resumed_run([&] { return build(yaml); }, Time{split_ms * 1'000'000}).digest,
              whole.digest)
        << split_ms;
}

}  // namespace
}  // namespace tactus::test
