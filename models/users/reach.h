// The reach of a virtual user (user.task, task_user.h): how long a movement takes, how it
// moves, how wide the hand opens, and how the hand is turned for a grasp. Pure functions;
// docs/users.md "Reach" gives the rules and their sources.
//
//   Duration   Fitts' law, Shannon form (as population.h): MT = a + b·log2(D/W + 1), D the
//              distance moved, W the object's extent along the movement (Bootsma et al. 1994:
//              Fitts' law holds for prehension with W the extent along the reach), times the
//              user's time_scale.
//   Transport  minimum jerk (Flash & Hogan 1985): p = p0 + s(τ)(p1 − p0), the orientation
//              slerped by s(τ), s = devices::min_jerk, τ = (t − t0)/MT.
//   Aperture   the maximum grip aperture MGA = a + b·w (w the object's width across the
//              grip), for a box at least w + the user's preshape margin,
//              a = 20 mm, b = 0.8 (people-and-hands.md §1: the slope measured for blocks is
//              larger than for cylinders, Verheij, Brenner & Smeets 2012; slope 0.7–0.9,
//              intercept assumed), reached at kMgaFraction of the reach (Hu et al. 2005;
//              Jeannerod 1984: closing starts with the slow final phase).
//   Orientation the neutral hand for each approach (below), then turned about the approach
//              axis so that the grip's opposition axis at the preshape lies along the grip
//              site's axis (grip_site.h): a mesh's from above, or the face axis of a box nearest
//              the axis at the middle of the path (digits meet surfaces at right angles,
//              Kleinholdermann et al. 2007); spheres, cylinders, capsules and meshes without a
//              site keep the neutral hand.
//     above    palm down (H's −Y along −z of W), fingers (H's −Z) along the horizontal reach
//              direction r;
//     side     palm facing medially (toward +z × r for a right hand, −z × r for a left),
//              fingers along r, thumb up.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Geometry>

#include "components/geometry/spatial.h"
#include "components/physics/scene.h"
#include "models/users/grip.h"
#include "models/users/grip_site.h"

namespace tactus::users {

// MT of Fitts' law in the Shannon form; D ≥ 0, W > 0 (a W ≤ 0 counts as 1 mm).
double fitts_duration_s(double a_s, double b_s, double distance_m, double width_m);

// The maximum grip aperture for an object `width_m` wide (m): a + b·w, but at least
// w + floor_margin_m. A block's grip passes the user's preshape margin (the aperture it closes
// from at the end of the reach): the linear law meets w itself at a / (1 − b) = 10 cm, where a
// hand would arrive with its digits on the block's faces, and the MGA grows more steeply with
// width for blocks than for round objects (Verheij, Brenner & Smeets 2012); a round object's
// passes 0 (the law alone).
inline constexpr double kMgaIntercept_m = 0.020;
inline constexpr double kMgaSlope = 0.8;
inline constexpr double kMgaFraction = 0.67;
double max_aperture_m(double width_m, double floor_margin_m);
// The path value at the end of the reach for an object width_m wide: the aperture w + margin_m,
// but never wider than max_aperture_m(w, floor_margin_m) (grip.h path values; the hand closes
// from there on).
double preshape_s(const GripGeometry& grip, double width_m, double margin_m, double floor_margin_m);

// A minimum-jerk move of a pose from `from` to `to`, starting at t0_ns and lasting
// duration_ns (a duration ≤ 0 is a jump). Before t0 it is at `from`, after the end at `to`.
struct Transport {
  static constexpr std::string_view type_name = "tactus.users.Transport";
  Pose from, to;
  int64_t t0_ns = 0, duration_ns = 0;
  Pose at(int64_t t_ns) const;
  int64_t end_ns() const { return t0_ns + duration_ns; }
  template <class V>
  void visit(V& v) {
    v("from", from);
    v("to", to);
    v("t0_ns", t0_ns);
    v("duration_ns", duration_ns);
  }
};

// The shape of a scene body as the user sees it: the body's shape about its centre of mass
// (a mesh's vertices shifted by its centre of mass, as the contact solver does).
class ObjectShape {
 public:
  explicit ObjectShape(const physics::Body& body);
  // max over the body's points x of (x − c)·d, c the centre of mass, for the body turned by
  // q_W (its orientation in W) and a unit direction d in W.
  double support_m(const Quat& q_W, const Eigen::Vector3d& d_W) const;
  // support(d) + support(−d): the body's width along d.
  double extent_m(const Quat& q_W, const Eigen::Vector3d& d_W) const;
  physics::Shape::Kind kind() const { return kind_; }
  // A mesh's vertices (about the centre of mass, body frame) and triangles; empty otherwise.
  const std::vector<Eigen::Vector3d>& vertices_m() const { return vertices_m_; }
  const std::vector<std::array<uint32_t, 3>>& triangles() const { return triangles_; }

 private:
  physics::Shape::Kind kind_;
  double radius_m_ = 0, length_m_ = 0;
  Eigen::Vector3d half_m_{0, 0, 0};
  std::vector<Eigen::Vector3d> vertices_m_;  // about the centre of mass, body frame
  std::vector<std::array<uint32_t, 3>> triangles_;
};

enum class Approach { kAbove, kSide };

// The neutral hand orientation R_WH for an approach along the horizontal reach direction r
// (its vertical part is ignored; a vertical r counts as +x).
Eigen::Quaterniond neutral_orientation(Approach approach, const Eigen::Vector3d& r_W, bool left);

// The turn about the unit axis `a_W` that brings the opposition axis o_W (in W, its part
// along a ignored) onto the nearest of ±u for u the object's face axes perpendicular to a:
// for a box, its three axes turned by q_W; for other shapes no turn (identity).
Eigen::Quaterniond snap_to_faces(physics::Shape::Kind kind, const Quat& q_W,
                                 const Eigen::Vector3d& a_W, const Eigen::Vector3d& o_W);

// The tilt that lets both digits meet a box's opposed faces: o_W the opposition axis (its
// horizontal part already along the face axis face_W), n_W the approach (palm normal), the box
// height_m along it. The digits, aperture_m apart, rise by aperture·|sin θ| across the box; if
// that is more than the height less inset_m at the top and the bottom (a digit's radius), the
// hand turns about the horizontal axis o × face by just enough to fit (digits meet surfaces at
// right angles, Kleinholdermann et al. 2007); else the identity.
Eigen::Quaterniond level_onto_faces(const Eigen::Vector3d& o_W, const Eigen::Vector3d& face_W,
                                    const Eigen::Vector3d& n_W, double height_m, double aperture_m,
                                    double inset_m);

// Where the hand goes to grasp: the wrist pose in W, the object's width across the grip, and
// the path values of the grip (grip.h) at the maximum aperture and at the end of the reach.
struct GraspTarget {
  Pose X_WH;
  double width_m = 0;
  double s_mga = 0, s_pre = 0;
};
// The grasp rule (docs/users.md "Reach"): the neutral hand for the approach along the
// horizontal reach direction r_W (from the hand toward the object), turned about the approach
// axis onto the grip site's axis (grip_site.h: a mesh's site from above) or snapped to a box's
// faces (the opposition axis at the middle of the path) and tilted so that both digits fit on
// them (level_onto_faces), then by the user's wrist error (roll,
// pitch, yaw in H); the width w is the site's (a mesh) or the object's extent along the
// opposition axis; s_mga opens to max_aperture_m(w, a box's margin_m), s_pre to w + margin_m
// but never wider than the MGA (the hand closes from there on); the grip centre at s_pre goes
// to the site
// (grip_site.h: a box's clear of ctx.clear_of, a mesh's, else the centre of mass), then along
// the palm normal the palm's face goes onto the object's surface in the palm's column
// (column_top_m) if `palm_contact` (power grasps) or if it would be inside it.
GraspTarget grasp_target(const GripGeometry& grip, const ObjectShape& shape, const Pose& X_WO,
                         Approach approach, const Eigen::Vector3d& r_W, bool left,
                         bool palm_contact, const Vec3& wrist_error_rad, double margin_m,
                         const SiteContext& ctx = {});

// A hand that withdraws before a regrasp (docs/users.md "Grip and closing", Regrasps): X_WH
// (already drawn back) moved on along the palm's normal (H's +Y, away from what the palm faces)
// until the thumb and index tips of the grip's open hand (s = 0) are at least clear_z_m high in
// W, if the normal rises by at least kWithdrawUp (its z in W: an approach from above); else
// X_WH.
inline constexpr double kWithdrawUp = 0.5;
Pose clear_above(const Pose& X_WH, const GripGeometry& grip, double clear_z_m);

// The unit launch direction that carries a ball thrown at `speed_m_s` from `from` to `to`
// under gravity g (m/s², > 0): the lower of the two ballistic angles, or 45° above the
// horizontal when the speed cannot reach the target.
Eigen::Vector3d launch_direction(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 double speed_m_s, double g_m_s2);

}  // namespace tactus::users
