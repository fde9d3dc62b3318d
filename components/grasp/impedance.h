// The math of the impedance coupling (grasp.coupling, coupling.h): poses, the rotation error,
// the spring-damper wrench in its explicit and implicit forms, the release wrench and the
// stability bound of the explicit form. Plain functions of their arguments, SI units, W frame.
//
// Quaternions are (w, x, y, z); a pose X_AB is frame B's origin and orientation in A, so
// X_AC = X_AB · X_BC and p_A = R_AB p_B + p_AB.
//
// Discretisation. ODE advances a free body by semi-implicit Euler over the step h:
//   v₁ = v₀ + h (F/m + g),   x₁ = x₀ + h v₁        (and ω₁ = ω₀ + h J⁻¹ (τ − ω₀ × J ω₀))
// with F, τ held over the step. Relative to a target that moves with constant velocity over
// the step, with y = p_O − p_T = −d, v = v_O − v_T:
//
//   explicit   F = k_T d − c_T v, evaluated at the step's start (equation 7). Then
//                v₁ = (1 − h c/m) v₀ − (h k/m) y₀,   y₁ = (1 − h² k/m) y₀ + h (1 − h c/m) v₀,
//              whose matrix has trace 2 − h² k/m − h c/m and determinant 1 − h c/m. Both
//              eigenvalues lie inside the unit circle (Jury) iff c > 0 and
//                h² k/m + 2 h c/m < 4
//              (c = 0 puts them on the circle: an oscillation that neither grows nor decays). The
//              rotation obeys the same bound with m the smallest principal moment.
//   implicit   backward Euler: F = k_T d₁ − c_T v₁ at the step's end, with d₁ = d − h v₁ and
//              v₁ = v + h (F/m + g) (gravity is part of the step, as in ODE). Solving for F:
//                F (1 + h c_T/m + h² k_T/m) = k_T d − (c_T + h k_T)(v + h g)
//              and, for the rotation with θ₁ = θ − h ω₁ (θ small) and ω₁ = ω + h J⁻¹ τ,
//                (J + (h c_R + h² k_R) 1) J⁻¹ τ = k_R θ − (c_R + h k_R) ω
//                τ = J (J + (h c_R + h² k_R) 1)⁻¹ (k_R θ − (c_R + h k_R) ω)
//              (J and J + a 1 commute, so the product is symmetric). With ODE's update this is
//              exactly implicit Euler of m ÿ = −k y − c ẏ + m g: A-stable, stable for any
//              k, c ≥ 0, and without gravity the energy ½ m v² + ½ k y² never grows. Leaving
//              g out of v₁ would make the held sag (1 + h c/m + h² k/m) times m g/k instead
//              of m g/k. It is the first-order implicit discretisation of the same
//              spring-damper that ODE's joint softness stands for (ERP = h k/(h k + c),
//              CFM = 1/(h k + c) in ODE's manual). The gyroscopic term is left out of the
//              rotational solve.
#pragma once

#include <array>

#include "components/devices/types.h"
#include "components/physics/types.h"

namespace tactus::grasp {

using Mat3 = std::array<double, 9>;  // row-major

// The velocity of the point p of a rigid motion whose point p_ref moves at v_ref while it
// turns at ω: v_ref + ω × (p − p_ref).
Vec3 point_velocity(const Vec3& v_ref, const Vec3& w_rad_s, const Vec3& p_ref, const Vec3& p);
double norm(const Vec3& v);

// J = R I Rᵀ: the inertia about the centre of mass in W of a body whose body-frame inertia is
// I_body and whose orientation is q (normalised first).
Mat3 world_inertia(const Mat3& I_body_kg_m2, const Quat& q);

struct Gains {
  double k_T_N_m = 0, c_T_N_s_m = 0;          // translation
  double k_R_N_m_rad = 0, c_R_N_m_s_rad = 0;  // rotation
};

// The object's deviation from its target: d = p_T − p_O, θ the rotation vector of q_T · q_O⁻¹
// (in W), v = v_O − v_T, ω = ω_O − ω_T.
struct Deviation {
  Vec3 d_m{}, theta_rad{}, v_m_s{}, w_rad_s{};
};
Deviation deviation(const physics::BodyState& target, const physics::BodyState& object);

// Equation 7: F = k_T d − c_T v, τ = k_R θ − c_R ω.
physics::Wrench explicit_wrench(const Gains& g, const Deviation& e);

// The backward-Euler wrench (above) for a body of mass m and world inertia J under gravity,
// step h > 0.
physics::Wrench implicit_wrench(const Gains& g, const Deviation& e, double mass_kg,
                                const Mat3& J_W_kg_m2, const Vec3& gravity_m_s2, double h_s);

// The wrench that gives a body with velocities (v_O, ω_O) the velocities (v, ω) after one
// semi-implicit Euler step of h under gravity g: F = m (v − v_O)/h − m g, τ = J (ω − ω_O)/h.
// Exact for v; for ω up to ODE's gyroscopic term, i.e. to O(h |ω|²).
physics::Wrench release_wrench(const physics::BodyState& object, const Vec3& v_m_s,
                               const Vec3& w_rad_s, double mass_kg, const Mat3& J_W_kg_m2,
                               const Vec3& gravity_m_s2, double h_s);

// h² k/m + 2 h c/m for stiffness k, damping c, mass (or moment of inertia) m and step h: the
// explicit form is stable iff it is below 4.
double stability_number(double k, double c, double m, double h_s);
// The supremum of the stable stiffnesses for damping c: (4 m − 2 h c)/h², ≤ 0 if the damping
// alone is unstable (c ≥ 2 m/h).
double largest_stable_stiffness(double c, double m, double h_s);

// The smallest eigenvalue of a symmetric 3×3 matrix (the smallest principal moment).
double smallest_eigenvalue(const Mat3& I_kg_m2);

}  // namespace tactus::grasp
