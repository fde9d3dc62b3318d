#include "components/grasp/hand_velocity.h"

#include <Eigen/Geometry>

namespace tactus::grasp {

HandVelocity least_squares_velocity(const std::vector<devices::Pose>& poses, double h_s) {
  const size_t n = poses.size();
  const double mean_k = 0.5 * static_cast<double>(n - 1);
  const Eigen::Quaterniond last_inv = to_eigen(poses.back().q).normalized().conjugate();
  Eigen::Vector3d sx = Eigen::Vector3d::Zero(), sphi = Eigen::Vector3d::Zero();
  double skk = 0;
  for (size_t k = 0; k < n; ++k) {
    const double dk = static_cast<double>(k) - mean_k;
    sx += dk * to_eigen(poses[k].p_m);
    sphi += dk * rotation_vector(to_eigen(poses[k].q).normalized() * last_inv);
    skk += dk * dk;
  }
  // Σ dk = 0, so Σ dk (x_k − x̄) = Σ dk x_k.
  return {to_vec3(Eigen::Vector3d(sx / (skk * h_s))), to_vec3(Eigen::Vector3d(sphi / (skk * h_s)))};
}

}  // namespace tactus::grasp
