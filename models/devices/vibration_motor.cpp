#include "models/devices/vibration_motor.h"

#include <algorithm>
#include <cmath>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include "components/kernel/value.h"

namespace tactus::devices {

struct ErmCvode {
  ErmParams p;
  std::array<double, kActuators> volts{};
  std::string last_error;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, abstol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  ~ErmCvode() {
    CVodeFree(&mem);
    SUNLinSolFree(ls);
    SUNMatDestroy(A);
    N_VDestroy(abstol);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
  }
};

namespace {

int rhs(realtype, N_Vector y, N_Vector dy, void* data) {
  const auto& cv = *static_cast<const ErmCvode*>(data);
  const ErmParams& p = cv.p;
  const double* x = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(dy);
  for (int m = 0; m < kActuators; ++m) {
    const double i = x[2 * m], w = x[2 * m + 1];
    d[2 * m] = (cv.volts[m] - p.R_ohm * i - p.k_V_s_per_rad * w) / p.L_H;
    d[2 * m + 1] = (p.k_V_s_per_rad * i - p.b_N_m_s_per_rad * w) / p.J_kg_m2;
  }
  return 0;
}

// The Jacobian is constant and block diagonal (one 2×2 block per motor).
int jacobian(realtype, N_Vector, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  const ErmParams& p = static_cast<const ErmCvode*>(data)->p;
  SUNMatZero(J);
  for (sunindextype m = 0; m < kActuators; ++m) {
    const sunindextype i = 2 * m, w = 2 * m + 1;
    SM_ELEMENT_D(J, i, i) = -p.R_ohm / p.L_H;
    SM_ELEMENT_D(J, i, w) = -p.k_V_s_per_rad / p.L_H;
    SM_ELEMENT_D(J, w, i) = p.k_V_s_per_rad / p.J_kg_m2;
    SM_ELEMENT_D(J, w, w) = -p.b_N_m_s_per_rad / p.J_kg_m2;
  }
  return 0;
}

void keep_error(int, const char*, const char* function, char* msg, void* data) {
  static_cast<ErmCvode*>(data)->last_error = std::string(function) + ": " + msg;
}

void check(int flag, const char* call) {
  if (flag < 0)
    throw RunError(std::string("haptic.sim: ") + call + " failed with flag " +
                   std::to_string(flag));
}

}  // namespace

ErmBank::ErmBank(const ErmParams& p, const SolverOptions& opt) : p_(p) {
  if (opt.method == SolverOptions::Method::kExact) return;
  cv_ = std::make_unique<ErmCvode>();
  ErmCvode& c = *cv_;
  c.p = p;
  check(SUNContext_Create(nullptr, &c.ctx), "SUNContext_Create");
  const sunindextype n = 2 * kActuators;
  c.y = N_VNew_Serial(n, c.ctx);
  c.abstol = N_VNew_Serial(n, c.ctx);
  for (sunindextype m = 0; m < kActuators; ++m) {
    NV_Ith_S(c.abstol, 2 * m) = opt.atol_A;
    NV_Ith_S(c.abstol, 2 * m + 1) = opt.atol_rad_s;
  }
  N_VConst(0.0, c.y);
  c.A = SUNDenseMatrix(n, n, c.ctx);
  c.ls = SUNLinSol_Dense(c.y, c.A, c.ctx);
  c.mem = CVodeCreate(opt.method == SolverOptions::Method::kBdf ? CV_BDF : CV_ADAMS, c.ctx);
  if (!c.y || !c.abstol || !c.A || !c.ls || !c.mem)
    throw RunError("haptic.sim: cannot allocate the CVODE solver");
  check(CVodeSetErrHandlerFn(c.mem, keep_error, &c), "CVodeSetErrHandlerFn");
  check(CVodeInit(c.mem, rhs, 0.0, c.y), "CVodeInit");
  check(CVodeSetUserData(c.mem, &c), "CVodeSetUserData");
  check(CVodeSVtolerances(c.mem, opt.rtol, c.abstol), "CVodeSVtolerances");
  check(CVodeSetLinearSolver(c.mem, c.ls, c.A), "CVodeSetLinearSolver");
  check(CVodeSetJacFn(c.mem, jacobian), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(c.mem, 100000), "CVodeSetMaxNumSteps");
}

ErmBank::~ErmBank() = default;

void ErmBank::advance(MotorState& x, const std::array<double, kActuators>& volts, double dt_s) {
  if (!cv_) {
    const double R = p_.R_ohm, L = p_.L_H, k = p_.k_V_s_per_rad, b = p_.b_N_m_s_per_rad,
                 J = p_.J_kg_m2;
    if (dt_s != phi_dt_s_) {
      Eigen::Matrix2d A;
      A << -R / L, -k / L, k / J, -b / J;
      const Eigen::Matrix2d phi = (A * dt_s).exp();
      phi_ = {phi(0, 0), phi(0, 1), phi(1, 0), phi(1, 1)};
      phi_dt_s_ = dt_s;
    }
    const double g = R * b + k * k;
    for (int m = 0; m < kActuators; ++m) {
      // The steady state for this voltage: i* = V b / (R b + k²), ω* = k V / (R b + k²).
      const double V = volts[m], i_ss = V * b / g, w_ss = k * V / g;
      const double di = x[2 * m] - i_ss, dw = x[2 * m + 1] - w_ss;
      x[2 * m] = i_ss + phi_[0] * di + phi_[1] * dw;
      x[2 * m + 1] = w_ss + phi_[2] * di + phi_[3] * dw;
    }
    return;
  }
  ErmCvode& c = *cv_;
  c.volts = volts;
  std::copy(x.begin(), x.end(), N_VGetArrayPointer(c.y));
  check(CVodeReInit(c.mem, 0.0, c.y), "CVodeReInit");
  check(CVodeSetStopTime(c.mem, dt_s), "CVodeSetStopTime");
  realtype reached = 0;
  const int flag = CVode(c.mem, dt_s, c.y, &reached, CV_NORMAL);
  if (flag < 0 || reached != dt_s)
    throw RunError("haptic.sim: CVODE did not reach the next activation (flag " +
                   std::to_string(flag) + "): " + c.last_error +
                   "; loosen rtol/atol or raise the rate");
  const double* y = N_VGetArrayPointer(c.y);
  std::copy(y, y + x.size(), x.begin());
}

double quantise_amplitude(double a) {
  if (!(a > 0)) return 0;  // also NaN
  return std::round(255.0 * std::min(a, 1.0)) / 255.0;
}

namespace {

ErmParams params_of(Config& cfg) {
  ErmParams p;
  p.V_rated_V = cfg.number("V_rated_V", p.V_rated_V, "V", "rated voltage (amplitude 1)", above(0));
  p.R_ohm = cfg.number("R_ohm", p.R_ohm, "ohm", "terminal resistance", above(0));
  p.L_H = cfg.number("L_H", p.L_H, "H", "winding inductance", above(0));
  p.k_V_s_per_rad = cfg.number("k_V_s_per_rad", p.k_V_s_per_rad, "V s/rad",
                               "back-EMF = torque constant", above(0));
  p.b_N_m_s_per_rad = cfg.number("b_N_m_s_per_rad", p.b_N_m_s_per_rad, "N m s/rad",
                                 "viscous friction", at_least(0));
  p.J_kg_m2 =
      cfg.number("J_kg_m2", p.J_kg_m2, "kg m^2", "rotor and eccentric mass inertia", above(0));
  return p;
}

SolverOptions options_of(Config& cfg) {
  SolverOptions o;
  const std::string method =
      cfg.choice("method", {"exact", "bdf", "adams"}, "exact",
                 "exact (the linear model's exact step), or CVODE's bdf or adams");
  o.method = method == "exact" ? SolverOptions::Method::kExact
             : method == "bdf" ? SolverOptions::Method::kBdf
                               : SolverOptions::Method::kAdams;
  o.rtol = cfg.number("rtol", o.rtol, "1", "CVODE relative tolerance (bdf, adams)", above(0));
  o.atol_A =
      cfg.number("atol_A", o.atol_A, "A", "CVODE absolute tolerance of the currents", above(0));
  o.atol_rad_s =
      cfg.number("atol_rad_s", o.atol_rad_s, "rad/s", "CVODE absolute tolerance of ω", above(0));
  return o;
}

}  // namespace

HapticSim::HapticSim(Config& cfg)
    : Component(cfg),
      p_(params_of(cfg)),
      bank_(std::make_unique<ErmBank>(p_, options_of(cfg))),
      amplitude_(this, {"amplitude", "1", "", "commanded, 0..1 per actuator"}, Amplitudes{}),
      acknowledged_(this, {"acknowledged", "1", "", "the quantised command, applied from now"}),
      vibration_(this, {"vibration", "1", "", "(ω/ω_rated)², normalised centripetal force"}),
      speed_rad_s_(this, {"speed_rad_s", "rad/s", "", "motor speeds"}),
      health_(this, {"health", "", "", "ok; samples counts the activations"}) {
  set_feedthrough(acknowledged_, {&amplitude_});
  set_feedthrough(vibration_, {});
  set_feedthrough(speed_rad_s_, {});
  set_feedthrough(health_, {});
}

void HapticSim::evaluate(Context& ctx) {
  const Memory& was = memory_.get();
  MotorState& x = memory_.next().x;
  const bool at_rest =
      std::all_of(was.x.begin(), was.x.end(), [](double v) { return v == 0; }) &&
      std::all_of(was.held.begin(), was.held.end(), [](double a) { return a == 0; });
  const std::optional<Time> t_prev = ctx.previous();
  if (t_prev && !at_rest) {
    std::array<double, kActuators> volts{};
    for (int m = 0; m < kActuators; ++m) volts[m] = was.held[m] * p_.V_rated_V;
    bank_->advance(x, volts, (ctx.now() - *t_prev).to_seconds());
  }
  const double w_rated = p_.omega_rated_rad_s();
  for (int m = 0; m < kActuators; ++m) {
    const double w = x[2 * m + 1];
    acknowledged_.value()[m] = quantise_amplitude(amplitude_.get()[m]);
    speed_rad_s_.value()[m] = w;
    vibration_.value()[m] = (w / w_rated) * (w / w_rated);
  }
  Health h;
  h.samples = static_cast<uint64_t>(ctx.activation()) + 1;
  health_.set(h);
}

void HapticSim::update(Context&) {
  memory_.next().held = acknowledged_.get();
}

}  // namespace tactus::devices
