#include "components/grasp/compound.h"

#include <Eigen/Geometry>

#include "components/geometry/trimesh.h"
#include "components/physics/ode_world.h"

namespace tactus::grasp {
namespace {

bool dynamic(const physics::Scene& s, int i) {
  return i >= 0 && !s.bodies[static_cast<size_t>(i)].is_static &&
         !s.bodies[static_cast<size_t>(i)].kinematic;
}

// Body i's centre of mass in W at the scene's pose (a mesh's is offset in its frame).
Eigen::Vector3d com_W(const physics::Body& b) {
  Eigen::Vector3d c = to_eigen(b.pose.p_m);
  if (b.shape.kind == physics::Shape::kMesh)
    c += to_eigen(b.pose.q).normalized() *
         to_eigen(geometry::mass_properties(b.shape.mesh, b.density_kg_m3, b.name).com_m);
  return c;
}

Eigen::Matrix3d mat(const Mat3& m) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = m[static_cast<size_t>(3 * r + c)];
  return M;
}

}  // namespace

CompoundInertia compound_inertia(const physics::Scene& scene, int body, bool jointed) {
  const physics::Body& held = scene.bodies[static_cast<size_t>(body)];
  const physics::MassInertia own = physics::mass_inertia(held);
  CompoundInertia out{own.mass_kg, own.I_kg_m2, {0, 0, 0}, {body}};
  if (!jointed) return out;
  for (size_t k = 0; k < out.bodies.size(); ++k)  // breadth first over dynamic-dynamic joints
    for (const physics::Joint& j : scene.joints) {
      if (!dynamic(scene, j.body1) || !dynamic(scene, j.body2)) continue;
      const int from = out.bodies[k];
      const int to = j.body1 == from ? j.body2 : j.body2 == from ? j.body1 : -1;
      if (to < 0) continue;
      bool known = false;
      for (int b : out.bodies) known = known || b == to;
      if (!known) out.bodies.push_back(to);
    }
  if (out.bodies.size() == 1) return out;
  const Eigen::Matrix3d R_b = to_eigen(held.pose.q).normalized().toRotationMatrix();
  const Eigen::Vector3d p_b = com_W(held);
  double M = 0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int i : out.bodies) {
    const physics::Body& b = scene.bodies[static_cast<size_t>(i)];
    const physics::MassInertia mi = physics::mass_inertia(b);
    const Eigen::Matrix3d R = to_eigen(b.pose.q).normalized().toRotationMatrix();
    const Eigen::Vector3d d = com_W(b) - p_b;
    M += mi.mass_kg;
    mc += mi.mass_kg * d;
    J += R * mat(mi.I_kg_m2) * R.transpose() +
         mi.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  const Eigen::Matrix3d J_b = R_b.transpose() * J * R_b;
  out.mass_kg = M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.I_kg_m2[static_cast<size_t>(3 * r + c)] = J_b(r, c);
  out.r_m = to_vec3(Eigen::Vector3d(R_b.transpose() * mc / M));
  return out;
}

}  // namespace tactus::grasp
