#include "components/physics/mesh_hand_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tactus::physics {
namespace {

double dot3(const dReal* a, const dReal* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The hand geom's support along u measured from its centre: max over the shape of (x − c)·u.
double support_m(dGeomID g, const dReal* u) {
  const dReal* R = dGeomGetRotation(g);  // row-major 3×4: column k is the body's axis k
  auto axis_dot = [&](int k) { return R[k] * u[0] + R[4 + k] * u[1] + R[8 + k] * u[2]; };
  switch (dGeomGetClass(g)) {
    case dSphereClass:
      return dGeomSphereGetRadius(g);
    case dCapsuleClass: {
      dReal r = 0, length = 0;
      dGeomCapsuleGetParams(g, &r, &length);
      return r + 0.5 * length * std::abs(axis_dot(2));
    }
    case dBoxClass: {
      dVector3 size;
      dGeomBoxGetLengths(g, size);
      double s = 0;
      for (int k = 0; k < 3; ++k) s += 0.5 * size[k] * std::abs(axis_dot(k));
      return s;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

double triangle_overlap_m(dGeomID hand, dGeomID mesh, int triangle, const dReal* u) {
  if (triangle < 0 || triangle >= dGeomTriMeshGetTriangleCount(mesh))
    return std::numeric_limits<double>::quiet_NaN();
  dVector3 v[3];
  dGeomTriMeshGetTriangle(mesh, triangle, &v[0], &v[1], &v[2]);
  const double top = std::max({dot3(v[0], u), dot3(v[1], u), dot3(v[2], u)});
  const double nearest = dot3(dGeomGetPosition(hand), u) - support_m(hand, u);
  return top - nearest;
}

AxisOverlap least_overlap(dGeomID hand, dGeomID mesh, int triangle, const dReal* u) {
  AxisOverlap best{triangle_overlap_m(hand, mesh, triangle, u), {u[0], u[1], u[2], 0}};
  if (std::isnan(best.overlap_m)) return best;
  dVector3 v[3];
  dGeomTriMeshGetTriangle(mesh, triangle, &v[0], &v[1], &v[2]);
  dVector3 face = {0, 0, 0, 0};  // (v1 − v0) × (v2 − v0): outward for ODE's winding
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    face[k] = (v[1][i] - v[0][i]) * (v[2][j] - v[0][j]) - (v[1][j] - v[0][j]) * (v[2][i] - v[0][i]);
  }
  const double length = std::sqrt(dot3(face, face));
  if (!(length > 0)) return best;  // a degenerate triangle has no face normal
  for (int k = 0; k < 3; ++k) face[k] /= length;
  const double along_face = triangle_overlap_m(hand, mesh, triangle, face);
  if (along_face < best.overlap_m) best = {along_face, {face[0], face[1], face[2], 0}};
  return best;
}

}  // namespace tactus::physics
