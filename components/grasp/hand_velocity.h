// A filtered hand velocity for grasp.coupling (parameter `velocity_window`): the least-squares
// slopes of the wrist's position and orientation over the last n poses, sampled every h.
//
// hand.kinematics differences the tracker, so at the FASTRAK's specification noise
// (0.8 mm, 60 Hz) its velocity carries about √2 · 0.8 mm · 60 /s ≈ 0.07 m/s of noise, which a
// release hands on to the object. The least-squares slope over n samples t_k = k h,
//   v = Σ (t_k − t̄)(x_k − x̄) / Σ (t_k − t̄)²,
// has the noise σ / √(Σ (t_k − t̄)²) of white position noise σ, and is exact for a constant
// velocity; it is the velocity at the window's middle, (n − 1) h / 2 ago, for a hand that
// accelerates. The angular velocity is the same slope of the rotation vectors
// φ_k = rotvec(q_k · q_last⁻¹) (in W, shortest path), exact for a constant ω while
// |ω| (n − 1) h < π.
#pragma once

#include <vector>

#include "components/devices/types.h"

namespace tactus::grasp {

struct HandVelocity {
  Vec3 v_m_s{}, w_rad_s{};
};

// The slopes of `poses` (oldest first, at least 2, spaced h_s apart).
HandVelocity least_squares_velocity(const std::vector<devices::Pose>& poses, double h_s);

}  // namespace tactus::grasp
