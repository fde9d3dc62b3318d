#include "components/physics/mesh_hand_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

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

using V = Eigen::Vector3d;

V vec(const dReal* a) {
  return {a[0], a[1], a[2]};
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
V closest_on_triangle(const V& p, const V& a, const V& b, const V& c) {
  const V ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const V bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const V cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The distance between segments pq and rs (Ericson 5.1.9).
double segment_distance_m(const V& p, const V& q, const V& r, const V& s) {
  const V d1 = q - p, d2 = s - r, w = p - r;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(w);
  double t1 = 0, t2 = 0;
  if (a <= 1e-18 && e <= 1e-18) return w.norm();
  if (a <= 1e-18) {
    t2 = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(w);
    if (e <= 1e-18) {
      t1 = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      t1 = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t2 = (b * t1 + f) / e;
      if (t2 < 0) {
        t2 = 0;
        t1 = std::clamp(-c / a, 0.0, 1.0);
      } else if (t2 > 1) {
        t2 = 1;
        t1 = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p + t1 * d1 - (r + t2 * d2)).norm();
}

// The distance from segment pq to triangle abc: 0 if the segment passes through it.
double segment_triangle_distance_m(const V& p, const V& q, const V& a, const V& b, const V& c) {
  const V n = (b - a).cross(c - a);
  const double sp = n.dot(p - a), sq = n.dot(q - a);
  if (sp * sq <= 0 && sp != sq) {  // crosses the plane: inside the triangle there?
    const V x = p + sp / (sp - sq) * (q - p);
    if ((closest_on_triangle(x, a, b, c) - x).squaredNorm() <= 1e-24) return 0;
  }
  double d = std::min((closest_on_triangle(p, a, b, c) - p).norm(),
                      (closest_on_triangle(q, a, b, c) - q).norm());
  for (const auto& [e0, e1] : {std::pair{a, b}, {b, c}, {c, a}})
    d = std::min(d, segment_distance_m(p, q, e0, e1));
  return d;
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
  // The hand's core (a capsule's axis, else its centre) in front of the plane: its furthest
  // point along the face normal, from the triangle's plane.
  const dReal* c = dGeomGetPosition(hand);
  double half_axis = 0;
  if (dGeomGetClass(hand) == dCapsuleClass) {
    dReal r = 0, length_m = 0;
    dGeomCapsuleGetParams(hand, &r, &length_m);
    const dReal* R = dGeomGetRotation(hand);
    const dReal axis[3] = {R[2], R[6], R[10]};
    half_axis = 0.5 * length_m * std::abs(dot3(axis, face));
  }
  best.behind = dot3(c, face) + half_axis - dot3(v[0], face) < 0;
  // A capsule's or sphere's own depth in the triangle (its core's distance from it, not from
  // its plane): bounds both overlaps where the core passes beside the triangle.
  const int kind = dGeomGetClass(hand);
  if (kind == dCapsuleClass || kind == dSphereClass) {
    dReal r = 0, length_m = 0;
    if (kind == dCapsuleClass) {
      dGeomCapsuleGetParams(hand, &r, &length_m);
    } else {
      r = dGeomSphereGetRadius(hand);
    }
    const dReal* R = dGeomGetRotation(hand);
    const V axis = 0.5 * length_m * V(R[2], R[6], R[10]);
    const double own = r - segment_triangle_distance_m(vec(c) - axis, vec(c) + axis, vec(v[0]),
                                                       vec(v[1]), vec(v[2]));
    best.overlap_m = std::min(best.overlap_m, own);
  }
  return best;
}

}  // namespace tactus::physics
