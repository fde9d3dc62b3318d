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

Mat3 mat3(const Eigen::Matrix3d& M) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[static_cast<size_t>(3 * r + c)] = M(r, c);
  return m;
}

}  // namespace

CompoundInertia compound_inertia(const physics::Scene& scene, int body, bool jointed) {
  const physics::Body& held = scene.bodies[static_cast<size_t>(body)];
  const physics::MassInertia own = physics::mass_inertia(held);
  CompoundInertia out{own.mass_kg, own.I_kg_m2, {{body, own.mass_kg, own.I_kg_m2, {}}}};
  if (!jointed) return out;
  std::vector<int> bodies{body};
  for (size_t k = 0; k < bodies.size(); ++k)  // breadth first over dynamic-dynamic joints
    for (const physics::Joint& j : scene.joints) {
      if (!dynamic(scene, j.body1) || !dynamic(scene, j.body2)) continue;
      const int from = bodies[k];
      const int to = j.body1 == from ? j.body2 : j.body2 == from ? j.body1 : -1;
      if (to < 0) continue;
      bool known = false;
      for (int b : bodies) known = known || b == to;
      if (!known) bodies.push_back(to);
    }
  if (bodies.size() == 1) return out;
  const Eigen::Matrix3d R_b = to_eigen(held.pose.q).normalized().toRotationMatrix();
  const Eigen::Vector3d p_b = com_W(held);
  double M = 0;
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  out.parts.clear();
  for (int i : bodies) {
    const physics::Body& b = scene.bodies[static_cast<size_t>(i)];
    const physics::MassInertia mi = physics::mass_inertia(b);
    const Eigen::Matrix3d R = to_eigen(b.pose.q).normalized().toRotationMatrix();
    const Eigen::Vector3d d = com_W(b) - p_b;
    const Eigen::Matrix3d I_W = R * mat(mi.I_kg_m2) * R.transpose();
    M += mi.mass_kg;
    J += I_W + mi.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    out.parts.push_back({i, mi.mass_kg, mat3(R_b.transpose() * I_W * R_b),
                         to_vec3(Eigen::Vector3d(R_b.transpose() * d))});
  }
  out.mass_kg = M;
  out.I_kg_m2 = mat3(R_b.transpose() * J * R_b);
  return out;
}

}  // namespace tactus::grasp
