// Where on an object a virtual user (user.task, task_user.h) puts the grip: the grip centre
// (midway between the thumb and index tips, grip.h) and the axis the digits oppose along.
// Pure functions; docs/users.md "Reach" gives the rules.
//
//   Box     the grip centre at the centre of mass, unless a body the task names (`clear of
//           NAME`) touches the box on the hand's way in (not on its far side: the table under
//           a tray does not count). Then it slides along the box's face axis u that is
//           perpendicular to the approach and to the opposition axis, toward the hand, to the
//           middle of the stretch where the digits are still on the box (a digit radius from
//           its end) and the hand, which lies on the hand's side of the grip centre, is a
//           digit radius clear of every such body (if the centre of mass is clear already, it
//           stays). No such stretch: the centre of mass.
//   Mesh    from above: candidate lines across the mesh every 5 mm in height (from a digit
//           radius above its lowest point) and in lateral offset from the centre of mass, with
//           horizontal headings every 5° from the object's own heading (heading_rad: the same
//           lines in the object's frame however it is turned about the vertical). Along each, the
//           horizontal section's width gives the preshape (reach.h preshape_s); the hand turned
//           about the vertical to head its opposition axis at the preshape along the line keeps
//           that axis's rise, and the line along that tilted axis through the section's middle is
//           cut with the triangles: the outermost two hits are the contacts, w apart. A line is a
//           site if w fits the grip (at least the path's narrowest aperture, at most the aperture
//           the hand arrives with: the MGA or w + margin, so the digits come down outside it) and
//           both contact normals lie within the friction cone (atan μ) of the line (antipodal). The
//           chosen site is the one nearest the centre of mass (ties: the smaller turn) such that
//           every line within kRobust steps of it (±1 cm in height and offset, ±10° in heading: the
//           default population's reach error is 4 mm per axis, its wrist error 5°) is a site
//           too, the palm's face at the preshape is above every vertex within half a hand
//           breadth of it (no backing off), and the digits come down outside each contact (a
//           digit radius out) over nothing of the mesh and above the table. No line has such
//           a neighbourhood: a smaller one (±1 step, then the line alone); none: the centre of
//           mass and the hand's own axis, as for other shapes.
//   Other   spheres, cylinders, capsules and side approaches to meshes: the centre of mass.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "components/geometry/spatial.h"
#include "models/users/grip.h"

namespace tactus::users {

class ObjectShape;

// A body the grip keeps clear of, as the user sees it now.
struct Neighbour {
  const ObjectShape* shape = nullptr;
  Pose X_WB;
};

// What the site rule knows beyond the object: the bodies the task names, the radius of the
// widest thumb or index link, half the hand's breadth (the palm's column) and the hand–object
// friction coefficient.
struct SiteContext {
  std::vector<Neighbour> clear_of;
  double digit_radius_m = 0.01;
  double palm_half_breadth_m = 0.0425;
  double mu = 0.5;
};

// The heading of an object turned by q_WO about the vertical: the horizontal angle (atan2 of
// its y and x in W) of the object's axis that lies most nearly horizontal (ties: the first of
// x, y, z). An object turned about the vertical by θ has its heading moved by θ.
double heading_rad(const Eigen::Quaterniond& q_WO);

// Whether body B touches object O: their extents along each of O's axes overlap within tol_m.
bool touches(const ObjectShape& o, const Pose& X_WO, const ObjectShape& b, const Pose& X_WB,
             double tol_m);

// The box rule: the grip centre in W for a box at X_WO gripped along `opposition_W` (a face
// axis), approached along `approach_W` (into the box) from the hand at `hand_W`. Nothing
// found: the centre of mass (and *found false if given).
Eigen::Vector3d box_site(const ObjectShape& box, const Pose& X_WO,
                         const Eigen::Vector3d& opposition_W, const Eigen::Vector3d& approach_W,
                         const Eigen::Vector3d& hand_W, const SiteContext& ctx,
                         bool* found = nullptr);

// A mesh site: the grip centre, the horizontal opposition axis (unit) and the width there.
struct MeshSite {
  Eigen::Vector3d centre_W;
  Eigen::Vector3d axis_W;
  double width_m = 0;
};

// The mesh rule for a hand coming from above with the neutral orientation R0 (reach.h): the
// site, or nothing. margin_m is the preshape margin (reach.h grasp_target).
std::optional<MeshSite> mesh_site(const ObjectShape& mesh, const Pose& X_WO,
                                  const GripGeometry& grip, const Eigen::Quaterniond& R0,
                                  double margin_m, const SiteContext& ctx);

// The highest point of the object along up_W (from its centre of mass) within radius_m of the
// line through at_W along up_W: for a mesh over its vertices in that column (−1e300 if none),
// for other shapes the support along up_W.
double column_top_m(const ObjectShape& s, const Pose& X_WO, const Eigen::Vector3d& at_W,
                    const Eigen::Vector3d& up_W, double radius_m);

// The turn about the unit axis a_W that brings o_W (its part along a ignored) onto the nearer
// of ±axis_W (its part along a ignored too); identity if either is along a.
Eigen::Quaterniond turn_onto(const Eigen::Vector3d& a_W, const Eigen::Vector3d& o_W,
                             const Eigen::Vector3d& axis_W);

}  // namespace tactus::users
