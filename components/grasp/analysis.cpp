#include "components/grasp/analysis.h"

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Dense>

#include "components/grasp/hull.h"
#include "components/grasp/nearest_facet.h"
#include "components/kernel/value.h"

namespace tactus::grasp {
namespace {

using Eigen::Vector3d;

Vector3d vec(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

std::string str(const Vec3& v) {
  return "(" + format_number(v[0]) + ", " + format_number(v[1]) + ", " + format_number(v[2]) + ")";
}

void check_finite(const Vec3& v, const std::string& field, const char* expected) {
  if (!finite(v))
    throw GraspInputError(field, "not a finite vector " + str(v) + "; expected " + expected);
}

void validate_contact(const GraspContact& c, const std::string& field) {
  check_finite(c.p_m, field + ".position", "the contact point in metres");
  const char* normal = "a unit vector pointing into the object";
  check_finite(c.n, field + ".normal", normal);
  const double length = vec(c.n).norm();
  if (length == 0)
    throw GraspInputError(field + ".normal", std::string("is zero; expected ") + normal);
  if (std::abs(length - 1) > kUnitTolerance)
    throw GraspInputError(field + ".normal", "not a unit vector (length " + format_number(length) +
                                                 "); expected " + normal);
  if (!std::isfinite(c.mu) || c.mu < 0 || c.mu > kMaxMu)
    throw GraspInputError(field + ".mu", "got " + format_number(c.mu) +
                                             "; expected a friction coefficient from 0 "
                                             "(frictionless) to " +
                                             format_number(kMaxMu));
  if (!std::isfinite(c.torsion_m) || c.torsion_m < 0)
    throw GraspInputError(field + ".torsion_m", "got " + format_number(c.torsion_m) +
                                                    "; expected a torsional friction length of "
                                                    "0 (hard finger) or more, in m");
  if (c.t1) {
    const char* tangent = "the first friction edge's direction, not parallel to the normal";
    check_finite(*c.t1, field + ".tangent", tangent);
    const Vector3d t = vec(*c.t1), n = vec(c.n) / length;
    if (!((t - t.dot(n) * n).norm() > 1e-6 * t.norm()))
      throw GraspInputError(field + ".tangent", "is zero or parallel to the normal " + str(c.n) +
                                                    "; expected " + tangent);
  }
}

// The LP on unit wrenches (its tolerances are absolute; the decision is scale-free).
bool closed(const std::vector<Wrench>& w) {
  std::vector<Wrench> unit = w;
  for (Wrench& x : unit) {
    double sum = 0;
    for (const double v : x) sum += v * v;
    const double length = std::sqrt(sum);
    if (length > 0)
      for (double& v : x) v /= length;
  }
  const std::optional<double> t = closure_margin(unit);
  return t && *t > kClosureMargin;
}

}  // namespace

// The expanding polytope, or the full hull if rounding broke it.
double closed_epsilon(const std::vector<Wrench>& w) {
  if (const std::optional<double> d = nearest_facet_distance(w)) return *d;
  return full_hull(w).epsilon;
}

GraspObject object_from_mesh(const geometry::TriMesh& mesh) {
  const geometry::MassProperties mp = geometry::mass_properties(mesh, 1.0, mesh.name);
  return GraspObject{mp.com_m, geometry::max_distance(mesh, mp.com_m)};
}

void validate(const std::vector<GraspContact>& contacts, const GraspObject& object, int edges) {
  if (edges < kMinEdges || edges > kMaxEdges)
    throw GraspInputError("friction_edges", "got " + std::to_string(edges) + "; expected " +
                                                std::to_string(kMinEdges) + " to " +
                                                std::to_string(kMaxEdges) +
                                                " edges of the friction pyramid (8 is usual)");
  check_finite(object.com_m, "object.com", "the centre of mass in metres");
  if (!std::isfinite(object.max_radius_m) || !(object.max_radius_m > 0))
    throw GraspInputError("object.max_radius",
                          "got " + format_number(object.max_radius_m) +
                              "; expected the largest distance from the centre of mass to a "
                              "vertex, in metres, finite and > 0");
  for (size_t i = 0; i < contacts.size(); ++i)
    validate_contact(contacts[i], "contacts[" + std::to_string(i) + "]");
}

Vec3 first_tangent(const GraspContact& c) {
  const Vector3d n = vec(c.n).normalized();
  Vector3d t;
  if (c.t1) {
    t = vec(*c.t1) - vec(*c.t1).dot(n) * n;
  } else {
    int least = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(n[i]) < std::abs(n[least])) least = i;
    t = n.cross(Vector3d::Unit(least));
  }
  t.normalize();
  return {t.x(), t.y(), t.z()};
}

std::vector<Wrench> edge_wrenches(const std::vector<GraspContact>& contacts,
                                  const GraspObject& object, int edges) {
  validate(contacts, object, edges);
  std::vector<Wrench> w;
  w.reserve(contacts.size() * edges);
  const double lambda = 1.0 / object.max_radius_m;
  for (const GraspContact& c : contacts) {
    const Vector3d n = vec(c.n).normalized(), t1 = vec(first_tangent(c)), t2 = n.cross(t1);
    const Vector3d d = vec(c.p_m) - vec(object.com_m);
    for (int j = 0; j < edges; ++j) {
      const double theta = 2 * std::numbers::pi * j / edges;
      const Vector3d f = n + c.mu * (std::cos(theta) * t1 + std::sin(theta) * t2);
      const Vector3d tau = lambda * d.cross(f);
      w.push_back({f.x(), f.y(), f.z(), tau.x(), tau.y(), tau.z()});
    }
    // A soft finger also resists turning about its normal: the normal force with a torque of
    // ± torsion_m per newton about n (the linearised limit surface's two torsion vertices).
    if (c.torsion_m > 0)
      for (const double sign : {1.0, -1.0}) {
        const Vector3d tau = lambda * (d.cross(n) + sign * c.torsion_m * n);
        w.push_back({n.x(), n.y(), n.z(), tau.x(), tau.y(), tau.z()});
      }
  }
  return w;
}

int wrench_rank(const std::vector<Wrench>& w) {
  if (w.empty()) return 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> m(6, static_cast<Eigen::Index>(w.size()));
  for (size_t i = 0; i < w.size(); ++i)
    for (int r = 0; r < 6; ++r) m(r, static_cast<Eigen::Index>(i)) = w[i][r];
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, Eigen::Dynamic>> svd(m);
  const auto& sigma = svd.singularValues();  // descending
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i)
    if (sigma[i] > kRankTolerance * sigma[0]) ++rank;
  return rank;
}

bool force_closure(const std::vector<Wrench>& w) {
  return wrench_rank(w) == 6 && closed(w);
}

double epsilon(const std::vector<Wrench>& w) {
  return force_closure(w) ? closed_epsilon(w) : 0;
}

GraspQuality analyse(const std::vector<GraspContact>& contacts, const GraspObject& object,
                     int edges, bool with_volume) {
  const std::vector<Wrench> w = edge_wrenches(contacts, object, edges);
  if (with_volume && w.size() > kMaxHullWrenches)
    throw GraspInputError("contacts",
                          std::to_string(contacts.size()) + " contacts × " + std::to_string(edges) +
                              " friction edges make " + std::to_string(w.size()) +
                              " wrenches; the volume (a full 6-D hull) takes at most " +
                              std::to_string(kMaxHullWrenches) + ": give fewer contacts or edges");
  GraspQuality q;
  q.wrenches = static_cast<int>(w.size());
  q.rank = wrench_rank(w);
  q.force_closure = q.rank == 6 && closed(w);
  if (q.force_closure) q.epsilon = closed_epsilon(w);
  if (with_volume && q.rank == 6) {
    const HullMeasures h = full_hull(w);
    if (!h.built || !(h.volume > 0))
      throw std::runtime_error("qhull could not build the hull of " + std::to_string(w.size()) +
                               " wrenches of rank 6, not even joggled (QJ)");
    q.volume = h.volume;
  }
  return q;
}

}  // namespace tactus::grasp
