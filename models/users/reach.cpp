#include "models/users/reach.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/geometry/trimesh.h"
#include "models/devices/virtual_user.h"

namespace tactus::users {

double fitts_duration_s(double a_s, double b_s, double distance_m, double width_m) {
  const double w = width_m > 0 ? width_m : 1e-3;
  return a_s + b_s * std::log2(std::max(0.0, distance_m) / w + 1);
}

double max_aperture_m(double width_m, double floor_margin_m) {
  return std::max(kMgaIntercept_m + kMgaSlope * width_m, width_m + floor_margin_m);
}

double preshape_s(const GripGeometry& grip, double width_m, double margin_m,
                  double floor_margin_m) {
  return std::max(grip.s_for_aperture(max_aperture_m(width_m, floor_margin_m)),
                  grip.s_for_aperture(width_m + margin_m));
}

Pose Transport::at(int64_t t_ns) const {
  if (duration_ns <= 0 || t_ns >= end_ns()) return to;
  if (t_ns <= t0_ns) return from;
  const double s =
      devices::min_jerk(static_cast<double>(t_ns - t0_ns) / static_cast<double>(duration_ns));
  Pose p;
  for (int i = 0; i < 3; ++i) p.p_m[i] = from.p_m[i] + s * (to.p_m[i] - from.p_m[i]);
  p.q = slerp(from.q, to.q, s);
  return p;
}

ObjectShape::ObjectShape(const physics::Body& b) : kind_(b.shape.kind) {
  const physics::Shape& s = b.shape;
  radius_m_ = s.radius_m;
  length_m_ = s.length_m;
  half_m_ = 0.5 * to_eigen(s.size_m);
  if (kind_ == physics::Shape::kMesh) {
    const Vec3 com =
        b.is_static
            ? Vec3{0, 0, 0}
            : geometry::mass_properties(s.mesh, b.density_kg_m3, "body '" + b.name + "'").com_m;
    for (const Vec3& v : s.mesh.vertices) vertices_m_.push_back(to_eigen(v) - to_eigen(com));
    triangles_ = s.mesh.triangles;
  }
}

double ObjectShape::support_m(const Quat& q_W, const Eigen::Vector3d& d_W) const {
  const Eigen::Vector3d d = to_eigen(q_W).conjugate() * d_W;  // in the body frame
  switch (kind_) {
    case physics::Shape::kSphere:
      return radius_m_;
    case physics::Shape::kBox:
      return half_m_.cwiseProduct(d.cwiseAbs()).sum();
    case physics::Shape::kCapsule:
      return radius_m_ + 0.5 * length_m_ * std::abs(d.z());
    case physics::Shape::kCylinder:
      return radius_m_ * std::sqrt(std::max(0.0, 1 - d.z() * d.z())) +
             0.5 * length_m_ * std::abs(d.z());
    case physics::Shape::kMesh: {
      double best = -1e300;
      for (const Eigen::Vector3d& v : vertices_m_) best = std::max(best, v.dot(d));
      return vertices_m_.empty() ? 0 : best;
    }
    case physics::Shape::kPlane:
      break;
  }
  return 0;
}

double ObjectShape::extent_m(const Quat& q_W, const Eigen::Vector3d& d_W) const {
  return support_m(q_W, d_W) + support_m(q_W, -d_W);
}

namespace {

Eigen::Vector3d horizontal(const Eigen::Vector3d& r) {
  Eigen::Vector3d h(r.x(), r.y(), 0);
  return h.norm() > 1e-9 ? h.normalized() : Eigen::Vector3d::UnitX();
}

}  // namespace

Eigen::Quaterniond neutral_orientation(Approach approach, const Eigen::Vector3d& r_W, bool left) {
  const Eigen::Vector3d r = horizontal(r_W), up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d y, z = -r;  // H's +Y (back of the hand) and +Z (fingers along −Z) in W
  if (approach == Approach::kAbove) {
    y = up;
  } else {
    const Eigen::Vector3d medial = left ? Eigen::Vector3d(-up.cross(r)) : up.cross(r);
    y = -medial;
  }
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return Eigen::Quaterniond(R).normalized();
}

Eigen::Quaterniond level_onto_faces(const Eigen::Vector3d& o_W, const Eigen::Vector3d& face_W,
                                    const Eigen::Vector3d& n_W, double height_m, double aperture_m,
                                    double inset_m) {
  const Eigen::Vector3d o = o_W.normalized(), n = n_W.normalized();
  const double rise = std::asin(std::min(1.0, std::abs(o.dot(n))));
  const double room = std::max(0.0, height_m - 2 * inset_m);
  const double allowed = std::asin(std::min(1.0, aperture_m > 0 ? room / aperture_m : 1.0));
  Eigen::Vector3d f = face_W - face_W.dot(n) * n;
  if (rise <= allowed || f.norm() < 1e-9) return Eigen::Quaterniond::Identity();
  if (f.dot(o) < 0) f = -f;
  const Eigen::Vector3d axis = o.cross(f);  // turns o toward the face axis f
  if (axis.norm() < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(rise - allowed, axis.normalized()));
}

Eigen::Quaterniond snap_to_faces(physics::Shape::Kind kind, const Quat& q_W,
                                 const Eigen::Vector3d& a_W, const Eigen::Vector3d& o_W) {
  if (kind != physics::Shape::kBox) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d a = a_W.normalized();
  const Eigen::Vector3d o = o_W - o_W.dot(a) * a;
  if (o.norm() < 1e-9) return Eigen::Quaterniond::Identity();
  const Eigen::Matrix3d R = to_eigen(q_W).toRotationMatrix();
  double best_angle = 0, best_cos = -2;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d u = R.col(k) - R.col(k).dot(a) * a;
    if (u.norm() < 0.5) continue;  // this face axis lies (nearly) along the approach
    u.normalize();
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector3d v = sign * u;
      const double c = v.dot(o.normalized());
      if (c > best_cos) {
        best_cos = c;
        best_angle = std::atan2(o.cross(v).dot(a), o.dot(v));
      }
    }
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(best_angle, a));
}

GraspTarget grasp_target(const GripGeometry& grip, const ObjectShape& shape, const Pose& X_WO,
                         Approach approach, const Eigen::Vector3d& r_W, bool left,
                         bool palm_contact, const Vec3& wrist_error_rad, double margin_m,
                         const SiteContext& ctx) {
  const Eigen::Quaterniond R0 = neutral_orientation(approach, r_W, left);
  const Eigen::Vector3d n = R0 * Eigen::Vector3d(0, -1, 0);  // the palm normal, toward the object
  const Eigen::Vector3d c = to_eigen(X_WO.p_m);
  const std::optional<MeshSite> mesh =
      shape.kind() == physics::Shape::kMesh && approach == Approach::kAbove
          ? mesh_site(shape, X_WO, grip, R0, margin_m, ctx)
          : std::nullopt;
  // The turn about the approach axis: the opposition axis at the preshape (s_axis) onto the
  // mesh site's axis, or onto the face axis of a box that the middle of the path snaps to.
  Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
  double s_axis = 0.5;
  if (mesh) {
    s_axis = preshape_s(grip, mesh->width_m, margin_m, 0);
    turn = turn_onto(n, R0 * grip.opposition_H(s_axis), mesh->axis_W);
  } else if (shape.kind() == physics::Shape::kBox) {
    const Eigen::Vector3d o = R0 * grip.opposition_H(0.5);
    const Eigen::Vector3d face = snap_to_faces(shape.kind(), X_WO.q, n, o) * o;
    s_axis = preshape_s(grip, shape.extent_m(X_WO.q, face.normalized()), margin_m, margin_m);
    turn = turn_onto(n, R0 * grip.opposition_H(s_axis), face);
    turn =
        level_onto_faces(turn * R0 * grip.opposition_H(s_axis), face, n, shape.extent_m(X_WO.q, n),
                         grip.aperture_m(s_axis), ctx.digit_radius_m) *
        turn;
  }
  const Eigen::Vector3d site =
      mesh ? mesh->centre_W
      : shape.kind() == physics::Shape::kBox
          ? box_site(shape, X_WO, turn * R0 * grip.opposition_H(s_axis), n, c - r_W, ctx)
          : c;
  const Eigen::Quaterniond R =
      (turn * R0 * quat_from_euler(wrist_error_rad, kRollPitchYaw)).normalized();
  GraspTarget g;
  g.width_m = mesh ? mesh->width_m : shape.extent_m(X_WO.q, R * grip.opposition_H(s_axis));
  const double floor_m = shape.kind() == physics::Shape::kBox ? margin_m : 0;  // a block's
  g.s_mga = grip.s_for_aperture(max_aperture_m(g.width_m, floor_m));
  g.s_pre = preshape_s(grip, g.width_m, margin_m, floor_m);
  Eigen::Vector3d p = site - R * grip.centre_H(g.s_pre);
  // Along the palm normal: the palm's face against the object's surface facing it (for a mesh,
  // its highest point in the palm's column).
  const Eigen::Vector3d n_W = R * Eigen::Vector3d(0, -1, 0), palm = p + R * grip.palm_face_H();
  const double face = (c - palm).dot(n_W);  // palm face to centre
  const double surface = column_top_m(shape, X_WO, palm, -n_W, ctx.palm_half_breadth_m);
  if (palm_contact || face < surface) p += (face - surface) * n_W;
  g.X_WH = {to_vec3(p), to_quat(R)};
  return g;
}

Pose clear_above(const Pose& X_WH, const GripGeometry& grip, double clear_z_m) {
  const Eigen::Quaterniond R = to_eigen(X_WH.q);
  const Eigen::Vector3d n = R * Eigen::Vector3d::UnitY(), p = to_eigen(X_WH.p_m);
  if (n.z() < kWithdrawUp) return X_WH;
  double low = std::numeric_limits<double>::infinity();
  for (const double side : {-0.5, 0.5})
    low = std::min(
        low, (p + R * (grip.centre_H(0) + side * grip.aperture_m(0) * grip.opposition_H(0))).z());
  if (low >= clear_z_m) return X_WH;
  return {to_vec3(p + (clear_z_m - low) / n.z() * n), X_WH.q};
}

Eigen::Vector3d launch_direction(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 double speed_m_s, double g_m_s2) {
  const Eigen::Vector3d d = to - from;
  const Eigen::Vector3d h = horizontal(d);
  const double x = Eigen::Vector3d(d.x(), d.y(), 0).norm(), z = d.z();
  const double v2 = speed_m_s * speed_m_s;
  const double disc = v2 * v2 - g_m_s2 * (g_m_s2 * x * x + 2 * z * v2);
  const double angle =
      disc >= 0 && x > 1e-9 ? std::atan((v2 - std::sqrt(disc)) / (g_m_s2 * x)) : std::atan(1.0);
  return std::cos(angle) * h + std::sin(angle) * Eigen::Vector3d::UnitZ();
}

}  // namespace tactus::users
