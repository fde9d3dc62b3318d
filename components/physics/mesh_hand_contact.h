#pragma once
// Hand-against-triangle-mesh contacts (OdeWorld's near callback): how deep the hand geom's own
// (exact, not grown) shape lies in the triangle a contact was found on, along the contact's
// normal. docs/scenes.md "Simulated hand", mesh contacts.

#include <ode/ode.h>

namespace tactus::physics {

// The overlap of `hand` (a capsule, sphere or box geom placed on its body) with triangle
// `triangle` of trimesh `mesh`, projected on `u` (unit, from the mesh toward the hand): the
// triangle's furthest vertex along u minus the hand's nearest point along u. Positive: they
// overlap that much along u (an upper bound of the penetration, the separating-axis test's
// for that axis); negative: apart by that much along u. NaN if the triangle index is not
// the mesh's or the geom is of another class.
double triangle_overlap_m(dGeomID hand, dGeomID mesh, int triangle, const dReal* u);

// The smaller of the overlaps along u and along the triangle's outward face normal, with its
// axis (unit, from the mesh toward the hand). Either bounds the penetration from above (and a
// gap along either bounds the distance from below), so the smaller is the tighter; the face
// normal is the one on the flat parts of a mesh, where ODE's capsule collider gives an
// internal edge's axis, tilted, with the depth along it. For a capsule or sphere, overlap_m is
// further bounded by its radius less its core's distance from the triangle (exact: minus the
// distance when apart), the axis kept. overlap_m NaN: as above.
// behind: the hand's core (a capsule's axis, a sphere's or box's centre) lies wholly behind
// the triangle's plane: the far side of a part thinner than the growth (a bunny's ear), or a
// hand already through the surface; either way the triangle does not push the hand out.
struct AxisOverlap {
  double overlap_m;
  dVector3 u;
  bool behind = false;
};
AxisOverlap least_overlap(dGeomID hand, dGeomID mesh, int triangle, const dReal* u);

}  // namespace tactus::physics
