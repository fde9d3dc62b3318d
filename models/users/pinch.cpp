#include "models/users/pinch.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "models/users/roll.h"

namespace tactus::users {
namespace {

struct Capsule {
  Eigen::Vector3d a, b;  // the segment's ends in H
  double r = 0;
  int proxy = -1;
};

// Digit f's distal capsule in H (of its capsules, the one whose centre is nearest its fingertip),
// the hand at its current state.
Capsule distal(const hand::HandModel& model, int f) {
  const Eigen::Vector3d tip = to_eigen(model.fingertip(f));
  double best = std::numeric_limits<double>::infinity();
  Capsule out;
  for (size_t i = 0; i < model.proxies().size(); ++i) {
    const hand::HandModel::Proxy& p = model.proxies()[i];
    if (p.shape != hand::HandModel::Proxy::kCapsule || p.region != f) continue;
    const devices::Pose& X = model.proxy_pose(static_cast<int>(i));
    const Eigen::Vector3d c = to_eigen(X.p_m), z = to_eigen(X.q) * Eigen::Vector3d::UnitZ();
    if ((c - tip).norm() < best)
      best = (c - tip).norm(),
      out = {c - p.size[1] * z, c + p.size[1] * z, p.size[0], static_cast<int>(i)};
  }
  return out;
}

// The segment end of c that reaches furthest along d.
Eigen::Vector3d end_toward(const Capsule& c, const Eigen::Vector3d& d) {
  return c.a.dot(d) >= c.b.dot(d) ? c.a : c.b;
}

}  // namespace

Pads pads_H(hand::HandModel& model, const devices::JointAngles& q) {
  model.set_state(model_angles(model, q));
  // Each distal capsule's segment end that reaches furthest toward the other digit (its surface
  // there is what touches an object between them).
  const Capsule t = distal(model, 0), i = distal(model, 1);
  const Eigen::Vector3d d = (0.5 * (i.a + i.b) - 0.5 * (t.a + t.b)).normalized();
  const Eigen::Vector3d thumb = end_toward(t, d), index = end_toward(i, -d);
  return {thumb + t.r * d,
          index - i.r * d,
          (index - thumb).normalized(),
          (index - thumb).norm() - t.r - i.r,
          t.proxy,
          i.proxy};
}

PinchPads::PinchPads(const hand::HandDimensions& dims) {
  hand::HandModel model(dims);
  const GraspType pinch = *find_grasp_type("pinch");
  for (int k = 0; k < GripGeometry::kSamples; ++k) {
    const double s = static_cast<double>(k) / (GripGeometry::kSamples - 1);
    const devices::JointAngles q = path_posture(pinch, {s, s, s, s, s});
    const Pads p = pads_H(model, q);
    gap_.push_back(p.gap_m);
    centre_.push_back(0.5 * (p.thumb + p.index));
    axis_.push_back(p.axis);
    roll_axis_.push_back(roll_axes_H(model, q).axis_H);
  }
}

double PinchPads::gap_m(double s) const {
  return sample_path(gap_, s);
}

double PinchPads::s_for_gap(double g) const {
  return least_s_at_most(gap_, g);
}

Eigen::Vector3d PinchPads::centre_H(double s) const {
  return sample_path(centre_, s);
}

Eigen::Vector3d PinchPads::axis_H(double s) const {
  return sample_path(axis_, s).normalized();
}

Eigen::Vector3d PinchPads::roll_axis_H(double s) const {
  return sample_path(roll_axis_, s).normalized();
}

Eigen::Vector3d pinch_face_axis(const Quat& q_W, const Eigen::Vector3d& o_W) {
  const Eigen::Matrix3d R = to_eigen(q_W).toRotationMatrix();
  // The box's axis most nearly vertical is left out: the pads cannot meet under or over it.
  int vertical = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(R(2, k)) > std::abs(R(2, vertical))) vertical = k;
  const Eigen::Vector3d o(o_W.x(), o_W.y(), 0);
  Eigen::Vector3d best = Eigen::Vector3d::UnitX();
  double best_cos = -1;
  for (int k = 0; k < 3; ++k) {
    if (k == vertical) continue;
    const Eigen::Vector3d u = R.col(k);
    const double c = std::abs(u.dot(o));
    if (c > best_cos) {
      best_cos = c;
      best = u.dot(o_W) < 0 ? Eigen::Vector3d(-u) : u;
    }
  }
  return best;
}

Eigen::Vector3d pinch_round_axis(const Quat& q_W, const Eigen::Vector3d& o_W) {
  const Eigen::Vector3d c = to_eigen(q_W) * Eigen::Vector3d::UnitZ();  // the body's own axis
  Eigen::Vector3d u = c.cross(Eigen::Vector3d::UnitZ());
  // Standing (its axis within about 1° of the vertical): every horizontal line is across it.
  if (u.norm() < 0.02) u = Eigen::Vector3d(o_W.x(), o_W.y(), 0);
  if (u.norm() < 1e-9) u = Eigen::Vector3d::UnitX();
  u.normalize();
  return u.dot(o_W) < 0 ? Eigen::Vector3d(-u) : u;
}

bool pinch_placed(physics::Shape::Kind kind) {
  return kind == physics::Shape::kBox || kind == physics::Shape::kCylinder ||
         kind == physics::Shape::kCapsule;
}

GraspTarget pinch_target(const PinchPads& pads, const GripGeometry& grip, const ObjectShape& shape,
                         const Pose& X_WO, Approach approach, const Eigen::Vector3d& r_W, bool left,
                         const Vec3& wrist_error_rad, double margin_m) {
  const Eigen::Quaterniond R0 = neutral_orientation(approach, r_W, left);
  const Eigen::Vector3d o = R0 * pads.axis_H(0.5);
  const Eigen::Vector3d u = shape.kind() == physics::Shape::kBox ? pinch_face_axis(X_WO.q, o)
                                                                 : pinch_round_axis(X_WO.q, o);
  GraspTarget g;
  g.width_m = shape.extent_m(X_WO.q, u);
  const double s_star = pads.s_for_gap(g.width_m);
  Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(R0 * pads.axis_H(s_star), u);
  if (shape.kind() != physics::Shape::kBox) {
    // Then about u, so that the roll's axis lies along the body's own axis c (the index's
    // flexion plane across it): the least turn of a's part across u onto ±c's.
    const Eigen::Vector3d c = to_eigen(X_WO.q) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d a = turn * R0 * pads.roll_axis_H(s_star);
    const Eigen::Vector3d a_u = a - a.dot(u) * u, c_u = c - c.dot(u) * u;
    if (a_u.norm() > 1e-9 && c_u.norm() > 1e-9) {
      const Eigen::Vector3d to = a_u.dot(c_u) < 0 ? Eigen::Vector3d(-c_u) : c_u;
      turn = Eigen::Quaterniond::FromTwoVectors(a_u, to) * turn;
    }
  }
  const Eigen::Quaterniond R =
      (turn * R0 * quat_from_euler(wrist_error_rad, kRollPitchYaw)).normalized();
  g.s_pre = pads.s_for_gap(g.width_m + 2 * margin_m);
  g.s_mga = std::min(g.s_pre, grip.s_for_aperture(max_aperture_m(g.width_m, margin_m)));
  g.X_WH = {to_vec3(to_eigen(X_WO.p_m) - R * pads.centre_H(s_star)), to_quat(R)};
  return g;
}

Eigen::Vector3d corrected_error_m(const Eigen::Vector3d& error_m, double primary_m) {
  const double e = error_m.norm();
  return e < primary_m ? Eigen::Vector3d(error_m * (e / primary_m)) : error_m;
}

}  // namespace tactus::users
