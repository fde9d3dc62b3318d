// The CyberTouch's vibrotactile actuators as eccentric-rotating-mass (ERM) DC motors, and
// haptic.sim (contract "haptic", devices/contracts.h).
//
// Each motor: L di/dt = V − R i − k ω,  J dω/dt = k i − b ω  (k_t = k_e = k), with
// V = a · V_rated and a the commanded amplitude, clamped to 0..1 and quantised to n/255 like the
// CyberTouch's amplitude byte. The eccentric mass's centripetal force grows as ω², so the
// vibration output is (ω/ω_rated)², ω_rated = k V_rated / (R b + k²) the steady speed at V_rated.
//
// Default parameters. ASSUMPTION: a generic 10 mm ERM, with numbers chosen to be typical; no
// source gives the CyberTouch actuators' data (docs/devices.md, "CyberTouch actuators"):
// V_rated 3 V, R 10 Ω, L 0.1 mH (τ_e = L/R = 10 µs), k 2.5 mV·s/rad, b 7e-8 N·m·s/rad,
// J 2.7e-8 kg·m². Then ω_rated = 1079 rad/s (172 Hz, 10 300 rpm), the mechanical time constant
// J R / (R b + k²) = 39 ms, the no-load current 30 mA and the stall current 300 mA.
//
// haptic.sim — at each activation t_k the six motors are advanced over (t_{k−1}, t_k] with the
// voltages acknowledged at t_{k−1} (zero-order hold), so each interval is a pure function of
// (state, voltages, Δt) and a checkpoint (state: i and ω per motor and the held command;
// t_{k−1} is Context::previous()) resumes bit-identically. `method` chooses how:
//   exact (default)  the model is linear with constant input over the interval, so each motor's
//                    step is exact: x(t_k) = x* + e^{A Δt} (x(t_{k−1}) − x*), x* the steady
//                    state for the voltage, e^{A Δt} (2 × 2, the same for all six motors)
//                    computed once per distinct Δt (Eigen's matrix exponential).
//   bdf, adams       SUNDIALS CVODE (one instance, 12 states), re-initialised at every
//                    activation from the saved state and stopped exactly at t_k
//                    (CVodeSetStopTime) — the general integrator, for models that are not
//                    linear; about ten times slower here (docs/performance.md).
// Rate: from the schedule (haptics usually 1 kHz). Feedthrough: acknowledged from amplitude;
// vibration, speed and health from state only.
// Ports:
//   in  amplitude     f64[6]          unit "1"      frame -  commanded, 0..1 (Amplitudes,
//                                                            kActuatorNames order)
//   out acknowledged  f64[6]          unit "1"      frame -  the quantised command, applied from
//                                                            now on
//   out vibration     f64[6]          unit "1"      frame -  (ω/ω_rated)², normalised centripetal
//                                                            force
//   out speed_rad_s   f64[6]          unit "rad/s"  frame -  motor speeds
//   out health        devices.Health  unit ""       frame -  ok; samples = activations so far
// Parameters:
//   V_rated_V        default 3        unit "V"          range (0, inf)
//       rated voltage (amplitude 1)
//   R_ohm            default 10       unit "ohm"        range (0, inf)
//       terminal resistance
//   L_H              default 1e-04    unit "H"          range (0, inf)
//       winding inductance
//   k_V_s_per_rad    default 0.0025   unit "V s/rad"    range (0, inf)
//       back-EMF = torque constant
//   b_N_m_s_per_rad  default 7e-08    unit "N m s/rad"  range [0, inf)
//       viscous friction
//   J_kg_m2          default 2.7e-08  unit "kg m^2"     range (0, inf)
//       rotor and eccentric mass inertia
//   method           default "exact"  unit ""           range {exact, bdf, adams}
//       the exact step of the linear model, or CVODE's bdf or adams
//   rtol             default 1e-08    unit "1"          range (0, inf)
//       CVODE relative tolerance (bdf, adams)
//   atol_A           default 1e-09    unit "A"          range (0, inf)
//       CVODE absolute tolerance of the currents
//   atol_rad_s       default 1e-06    unit "rad/s"      range (0, inf)
//       CVODE absolute tolerance of ω
#pragma once

#include <array>
#include <memory>
#include <string>

#include "components/devices/types.h"
#include "components/kernel/component.h"

namespace tactus::devices {

struct ErmParams {
  double V_rated_V = 3.0;
  double R_ohm = 10.0;
  double L_H = 1e-4;
  double k_V_s_per_rad = 2.5e-3;
  double b_N_m_s_per_rad = 7e-8;
  double J_kg_m2 = 2.7e-8;
  // The steady speed at V_rated.
  double omega_rated_rad_s() const {
    return k_V_s_per_rad * V_rated_V / (R_ohm * b_N_m_s_per_rad + k_V_s_per_rad * k_V_s_per_rad);
  }
};

struct SolverOptions {
  enum class Method { kExact, kBdf, kAdams } method = Method::kExact;
  double rtol = 1e-8;
  double atol_A = 1e-9;
  double atol_rad_s = 1e-6;
};

// State of the six motors: (i_A, ω_rad_s) per motor, motor m at 2m and 2m + 1.
using MotorState = std::array<double, 2 * kActuators>;

struct ErmCvode;  // the CVODE memory of an ErmBank (vibration_motor.cpp)

// Six ERM motors, stepped exactly or integrated by one CVODE instance (SolverOptions::method).
class ErmBank {
 public:
  ErmBank(const ErmParams& p, const SolverOptions& opt);
  ~ErmBank();
  ErmBank(const ErmBank&) = delete;
  ErmBank& operator=(const ErmBank&) = delete;
  // Advances x by dt_s > 0 with constant voltages: exactly, or restarting CVODE from x and
  // stopping exactly at dt_s. Throws RunError if CVODE fails.
  void advance(MotorState& x, const std::array<double, kActuators>& volts, double dt_s);

 private:
  ErmParams p_;
  std::unique_ptr<ErmCvode> cv_;  // null for the exact step
  double phi_dt_s_ = -1;          // the interval e^{A Δt} was computed for
  std::array<double, 4> phi_{};   // e^{A Δt}, row-major
};

// The CyberTouch's byte quantisation of a commanded amplitude: round(255 · clamp(a, 0, 1))/255.
double quantise_amplitude(double a);

class HapticSim final : public Component {
 public:
  explicit HapticSim(Config& cfg);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;

  struct Memory {
    static constexpr std::string_view type_name = "tactus.devices.HapticSimMemory";
    MotorState x{};     // per motor: current (A) and speed (rad/s)
    Amplitudes held{};  // the command acknowledged at the last activation
    template <class V>
    void visit(V& v) {
      v("x", x);
      v("held", held);
    }
  };

 private:
  ErmParams p_;
  std::unique_ptr<ErmBank> bank_;
  Input<Amplitudes> amplitude_;
  Output<Amplitudes> acknowledged_;
  Output<Amplitudes> vibration_;
  Output<std::array<double, kActuators>> speed_rad_s_;
  Output<Health> health_;
  State<Memory> memory_{this, "motors", "the motors' currents and speeds, the held command"};
};

}  // namespace tactus::devices
