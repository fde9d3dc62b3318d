// grasp.coupling — the impedance coupling (the paper's equation 7): while the classifier holds
// an object, a six-degree-of-freedom spring-damper pulls it to the pose it had in the palm
// when the grasp began. One instance per graspable object.
//
// Rate: 1 / step (leave `rate:` out); activations that are not `step` apart stop the run.
// Feedthrough: every output from every input. Connect `object` directly from physics.ode (it
// has no feedthrough) and `wrench` directly back: the wrench computed from the state at t is
// applied in the step from t to t + h.
//
// Ports:
//   in  grasp    grasp.ObjectGrasp  unit ""        frame -  the classifier's `<object>` output;
//                                                           only `held` is used
//   in  object   physics.BodyState  unit ""        frame W  physics.ode's `<object>` output: the
//                                                           COM pose (body axes) and velocity
//   in  palm     devices.Pose       unit ""        frame W  hand.kinematics' palm_frame
//   in  wrist    devices.Pose       unit ""        frame W  hand.kinematics' wrist
//   in  v_m_s    f64[3]             unit "m/s"     frame W  the wrist frame's linear velocity
//   in  w_rad_s  f64[3]             unit "rad/s"   frame W  the hand's angular velocity
//   out wrench   physics.Wrench     unit ""        frame W  force at the COM (N) and torque (N m):
//                                                           to physics.ode's `<object>_wrench`
//   out target   physics.BodyState  unit ""        frame W  the pose and velocity the spring pulls
//                                                           toward (the object's own pose when not
//                                                           held), for traces
//   out error    f64[2]             unit "m, rad"  frame -  [|d| in m, |θ| in rad] while held, else
//                                                           [0, 0]
//   out <b>_wrench  physics.Wrench  unit ""     frame W  with `compound`, per other body b of the
//                                                        compound: its weight (compensation)
//                                                        and release wrench, to physics.ode's
//                                                        `<b>_wrench`
// Parameters:
//   scene          default ""          unit ""           range -
//       the physics scene file physics.ode reads (required): the object's mass, inertia and gravity
//       come from it, exactly as ODE gets them
//   object         default ""          unit ""           range -
//       the body, a dynamic body of the scene (required)
//   step           default 0.005 s     unit ""           range (0, inf)
//       physics.ode's step h (both must agree)
//   integration    default "explicit"  unit ""           range {explicit, implicit}
//       explicit (equation 7 as written) or implicit (backward Euler, stable for any gains); see
//       impedance.h
//   k_T_N_m        default 1000        unit "N/m"        range [0, inf)
//       translational stiffness
//   c_T_N_s_m      default 25          unit "N s/m"      range [0, inf)
//       translational damping
//   k_R_N_m_rad    default 0.6         unit "N m/rad"    range [0, inf)
//       rotational stiffness
//   c_R_N_m_s_rad  default 0.015       unit "N m s/rad"  range [0, inf)
//       rotational damping
//   gravity_compensation  default false  unit ""  range {false, true}
//       while held, add the weight's feed-forward F = −m g (with `compound`, each body's −m_i g
//       on its own wrench output), so a held object at rest does not sag by M g/k_T (the
//       paper has no compensation)
//   compound       default false       unit ""           range {false, true}
//       the mass and inertia are those of the held body and every dynamic body jointed to it
//       (compound.h: a handle and a board count together; joints to static geometry, kinematic
//       bodies or the world are not followed); false: the held body alone. Each other body b
//       of the compound gets an output `<b>_wrench` (its own weight and release wrench), to be
//       connected to physics.ode's `<b>_wrench`
//   velocity_window  default 0 s       unit ""           range [0 s, inf)
//       0: the hand's velocity is the v_m_s and w_rad_s inputs; > 0: the least-squares slopes
//       of the wrist pose over the activations of the last velocity_window (at least 2 poses;
//       hand_velocity.h), for the target's velocity and the release; the estimate lags by
//       half the window. At the FASTRAK's specification noise 100 ms (recommended) divides
//       the noise of a release's velocity by 7, to 0.018 m/s RMS (docs/grasp.md)
// The defaults suit the paper's hand-sized objects, a 0.2 kg cube of 6 cm (principal moment
// I = m s²/6 = 1.2e-4 kg m²): both springs get ω₀ = √(k/m) = √(k_R/I) = 70.7 rad/s (11 Hz)
// and ζ = c/(2√(k m)) = 0.88, a little below critical: an offset settles within
// 4/(ζω₀) = 64 ms with 0.3 % overshoot. Then h² k/m + 2 h c/m = 1.375 at 5 ms,
// well inside the explicit bound 4: stable for objects down to 0.07 kg (and I down to
// 4.1e-5 kg m²) with these gains. The sag of a held object is m g/k_T = 2 mm for 0.2 kg. For
// another object scale the gains with its mass (k_T, c_T ∝ m) and inertia (k_R, c_R ∝ I).
//
// Behaviour, at each activation with held = grasp.held:
//   held 0 → 1   X_PO = X_WP⁻¹ · X_WO is frozen: the object's COM frame in the palm frame.
//   held         X_WT = X_WP · X_PO; v_T = v_wrist + ω × (p_T − p_wrist), ω_T = ω. With
//                d = p_T − p_O, θ = rotation vector of q_T · q_O⁻¹ (shortest path, |θ| ≤ π),
//                v = v_O − v_T, ω_rel = ω_O − ω_T:
//                  explicit  F = k_T d − c_T v,  τ = k_R θ − c_R ω_rel
//                  implicit  impedance.h's backward-Euler form (J = R I Rᵀ the world inertia)
//                Without gravity_compensation a held object at rest sags by m g/k_T below
//                its place, exactly so in both forms (a fixed point of ODE's step); with it
//                every body's wrench gains its −m_i g and the implicit form is solved without
//                gravity, so the place itself is the fixed point. A hand
//                accelerating at a adds m a/k_T and, in the explicit form, ODE's
//                end-of-step velocity update another −(c_T h/2k_T) a
//                (tests/components/grasp/coupling_test.cpp derives both).
//   held 1 → 0   for this one step, the wrench after which ODE's semi-implicit Euler step
//                (v ← v + h (F/m + g)) leaves the object with the hand's velocity at its COM,
//                v_h = v_wrist + ω × (p_O − p_wrist), ω_h = ω:
//                  F = m (v_h − v_O)/h − m g,  τ = J (ω_h − ω_O)/h
//                (with `compound`, the same per body i on its own output, with its m_i, J_i
//                and the rigid motions at its centre of mass c_i = p_O + R_O d_i: the hand's
//                v_wrist + ω × (c_i − p_wrist) for the object's v_O + ω_O × (c_i − p_O), so no
//                joint has to pass an impulse on) so that a released object flies off with the
//                hand's motion. Contacts during
//                that step add their impulses to it, and ODE's gyroscopic term makes ω exact
//                only to O(h |ω|²). `target` carries (p_O, q_O, v_h, ω_h).
//   not held     zero wrench.
// Checked at elaboration: scene and object given, object a dynamic body, step > 0, no `rate:`
// other than 1 / step, gains not negative, and for `explicit` h² k_T/m + 2 h c_T/m < 4 and
// h² k_R/I_min + 2 h c_R/I_min < 4 (I_min the smallest principal moment); the error gives the
// largest stable stiffness.
// With `compound`, m is M and I the compound's inertia about the held body's centre of mass
// (compound.h) in the stability rule and the implicit form; the translational and rotational
// springs are solved apart (their coupling through the offset of the compound's centre of mass
// is left out).
// Declared state `memory` (the kernel commits and saves it): held, X_PO, and the releases for
// report(); with velocity_window > 0 also `wrist_poses`, the window's wrist poses.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "components/devices/types.h"
#include "components/grasp/compound.h"
#include "components/grasp/impedance.h"
#include "components/grasp/types.h"
#include "components/kernel/component.h"
#include "components/physics/scene.h"
#include "components/physics/types.h"

namespace tactus::grasp {

class Coupling final : public Component {
 public:
  Coupling(Config& cfg, const physics::SceneLoaders& loaders);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;
  // Each release: when, and the speed the release gave the object (the hand's at its COM).
  std::vector<std::string> report() const override;

 private:
  Duration step_;
  Gains gains_;
  bool implicit_;
  bool gravity_compensation_;
  double mass_kg_;
  Mat3 I_kg_m2_;  // about the COM, body frame (the compound's about it, with `compound`)
  std::vector<CompoundPart> parts_;  // the held body, and with `compound` those jointed to it
  size_t window_ = 0;                // poses in the velocity window (0: the inputs' velocities)
  Vec3 gravity_m_s2_;
  Input<ObjectGrasp> grasp_;
  Input<physics::BodyState> object_;
  Input<devices::Pose> palm_, wrist_;
  Input<std::array<double, 3>> v_m_s_, w_rad_s_;
  Output<physics::Wrench> wrench_;
  Output<physics::BodyState> target_;
  Output<std::array<double, 2>> error_;
  std::vector<std::unique_ptr<Output<physics::Wrench>>> part_wrenches_;  // parts 1.. (compound)
  struct Release {
    static constexpr std::string_view type_name = "tactus.grasp.Release";
    int64_t t_ns = 0;
    double speed_m_s = 0;  // the object's, leaving the hand
    template <class V>
    void visit(V& v) {
      v("t_ns", t_ns);
      v("speed_m_s", speed_m_s);
    }
  };
  struct Memory {
    static constexpr std::string_view type_name = "tactus.grasp.CouplingMemory";
    bool held = false;
    devices::Pose X_PO;             // the object's frozen pose in the palm frame, while held
    std::vector<Release> releases;  // for report()
    template <class V>
    void visit(V& v) {
      v("held", held);
      v("X_PO", X_PO);
      v("releases", releases);
    }
  };
  State<Memory> memory_{this, "memory", "held, the object's pose in the palm, the releases"};
  struct WristPoses {
    static constexpr std::string_view type_name = "tactus.grasp.WristPoses";
    std::vector<devices::Pose> poses;  // oldest first, at most window_
    template <class V>
    void visit(V& v) {
      v("poses", poses);
    }
  };
  std::unique_ptr<State<WristPoses>> wrist_poses_;  // velocity_window > 0 only
  std::string object_name_;
};

}  // namespace tactus::grasp
