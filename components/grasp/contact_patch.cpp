#include "components/grasp/contact_patch.h"

#include <cmath>

#include "components/geometry/spatial.h"

namespace tactus::grasp {

void patch_contacts(const GraspContact& contact, const physics::Body& body,
                    const physics::BodyState& state, double patch_radius_m,
                    std::vector<GraspContact>& out) {
  out.push_back(contact);
  if (patch_radius_m <= 0 || body.shape.kind != physics::Shape::kBox) return;
  const Eigen::Quaterniond R_WB = to_eigen(state.q).normalized();
  const Eigen::Vector3d p_B = R_WB.conjugate() * (to_eigen(contact.p_m) - to_eigen(state.p_m));
  Eigen::Vector3d half;
  for (int k = 0; k < 3; ++k) half[k] = 0.5 * body.shape.size_m[static_cast<size_t>(k)];
  // The faces within the patch: the point within a of the face's plane and of its rectangle
  // (at most three), kept only if there are two or more.
  const size_t first = out.size();
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      if (std::abs(side * p_B[axis] - half[axis]) > patch_radius_m) continue;
      bool over = true;
      for (int k = 0; k < 3; ++k)
        if (k != axis && std::abs(p_B[k]) > half[k] + patch_radius_m) over = false;
      if (!over) continue;
      Eigen::Vector3d on_B = p_B.cwiseMax(-half).cwiseMin(half);
      on_B[axis] = side * half[axis];
      Eigen::Vector3d n_B = Eigen::Vector3d::Zero();
      n_B[axis] = -side;  // into the box
      GraspContact face = contact;
      face.p_m = to_vec3(to_eigen(state.p_m) + R_WB * on_B);
      face.n = to_vec3(R_WB * n_B);
      face.t1.reset();
      out.push_back(face);
    }
  if (out.size() - first < 2) out.resize(first);
}

}  // namespace tactus::grasp
