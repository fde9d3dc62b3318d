#include "components/physics/spin.h"

namespace tactus::physics {
namespace {

using Vec = std::array<double, 3>;

// Rᵀ v and R v for ODE's row-major 3 × 4 rotation.
Vec to_body(const dReal* R, const Vec& v) {
  Vec b{};
  for (int k = 0; k < 3; ++k) b[k] = R[k] * v[0] + R[4 + k] * v[1] + R[8 + k] * v[2];
  return b;
}
Vec to_world(const dReal* R, const Vec& b) {
  Vec v{};
  for (int r = 0; r < 3; ++r) v[r] = R[4 * r] * b[0] + R[4 * r + 1] * b[1] + R[4 * r + 2] * b[2];
  return v;
}

// I b and I⁻¹ b for ODE's body-frame inertia (rows of stride 4, symmetric positive definite).
Vec times(const dMass& m, const Vec& b) {
  Vec y{};
  for (int r = 0; r < 3; ++r)
    y[r] = m.I[4 * r] * b[0] + m.I[4 * r + 1] * b[1] + m.I[4 * r + 2] * b[2];
  return y;
}
Vec solve(const dMass& m, const Vec& y) {
  const auto I = [&](int r, int c) { return m.I[4 * r + c]; };
  // The adjugate over the determinant (cofactors of a symmetric matrix).
  const double c00 = I(1, 1) * I(2, 2) - I(1, 2) * I(2, 1);
  const double c01 = I(1, 2) * I(2, 0) - I(1, 0) * I(2, 2);
  const double c02 = I(1, 0) * I(2, 1) - I(1, 1) * I(2, 0);
  const double c11 = I(0, 0) * I(2, 2) - I(0, 2) * I(2, 0);
  const double c12 = I(0, 2) * I(1, 0) - I(0, 0) * I(1, 2);
  const double c22 = I(0, 0) * I(1, 1) - I(0, 1) * I(1, 0);
  const double det = I(0, 0) * c00 + I(0, 1) * c01 + I(0, 2) * c02;
  return {(c00 * y[0] + c01 * y[1] + c02 * y[2]) / det,
          (c01 * y[0] + c11 * y[1] + c12 * y[2]) / det,
          (c02 * y[0] + c12 * y[1] + c22 * y[2]) / det};
}

// I = i 1: then L ∥ ω for every ω, ODE's update already keeps it, and recomputing ω would only
// change its rounding.
bool isotropic(const dMass& m) {
  const dReal* I = m.I;
  return I[1] == 0 && I[2] == 0 && I[4] == 0 && I[6] == 0 && I[8] == 0 && I[9] == 0 &&
         I[0] == I[5] && I[5] == I[10];
}

}  // namespace

void SpinKeeper::before(const std::vector<dBodyID>& bodies) {
  kept_.clear();
  for (const dBodyID b : bodies) {
    if (!dBodyIsEnabled(b) || dBodyIsKinematic(b) || dBodyGetNumJoints(b) > 0) continue;
    const dReal* tau = dBodyGetTorque(b);
    if (tau[0] != 0 || tau[1] != 0 || tau[2] != 0) continue;
    dMass m;
    dBodyGetMass(b, &m);
    if (isotropic(m)) continue;
    const dReal* R = dBodyGetRotation(b);
    const dReal* w = dBodyGetAngularVel(b);
    kept_.push_back({b, to_world(R, times(m, to_body(R, {w[0], w[1], w[2]})))});
  }
}

void SpinKeeper::after() const {
  for (const Kept& k : kept_) {
    dMass m;
    dBodyGetMass(k.body, &m);
    const dReal* R = dBodyGetRotation(k.body);
    const Vec w = to_world(R, solve(m, to_body(R, k.L)));
    dBodySetAngularVel(k.body, w[0], w[1], w[2]);
  }
}

}  // namespace tactus::physics
