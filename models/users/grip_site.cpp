#include "models/users/grip_site.h"

#include <algorithm>
#include <cmath>

#include "models/users/reach.h"

namespace tactus::users {
namespace {

constexpr double kStep_m = 0.005;                        // heights and lateral offsets
constexpr double kAxisStep_rad = 3.14159265358979 / 36;  // 5°
constexpr double kTouch_m = 0.005;                       // a body this close touches
constexpr double kTurnCost_m_rad = 0.001;  // ties between sites: the smaller turn of the hand
// A mesh site's neighbours that must be sites too: ±2 steps (1 cm, 2.5 SD of the default
// population's reach error per axis; 10°, 2 SD of its wrist error).
constexpr int kRobust = 2;

// [lo, hi] of a shape at X along the unit direction d of W.
std::pair<double, double> interval(const ObjectShape& s, const Pose& X, const Eigen::Vector3d& d) {
  const double c = to_eigen(X.p_m).dot(d);
  return {c - s.support_m(X.q, -d), c + s.support_m(X.q, d)};
}

// A hit of a line with a triangle: the line parameter and the triangle's unit normal.
struct Hit {
  double t;
  Eigen::Vector3d n;
};

// Möller–Trumbore: where the line p + t·d crosses triangle (a, b, c), if it does.
std::optional<Hit> cross(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                         const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  return Hit{e2.dot(q) / det, e1.cross(e2).normalized()};
}

}  // namespace

double heading_rad(const Eigen::Quaterniond& q_WO) {
  const Eigen::Matrix3d R = q_WO.toRotationMatrix();
  int k_best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(R(2, k)) < std::abs(R(2, k_best)) - 1e-9) k_best = k;
  return std::atan2(R(1, k_best), R(0, k_best));
}

bool touches(const ObjectShape& o, const Pose& X_WO, const ObjectShape& b, const Pose& X_WB,
             double tol_m) {
  const Eigen::Matrix3d R = to_eigen(X_WO.q).toRotationMatrix();
  for (int k = 0; k < 3; ++k) {
    const auto [o0, o1] = interval(o, X_WO, R.col(k));
    const auto [b0, b1] = interval(b, X_WB, R.col(k));
    if (b0 > o1 + tol_m || b1 < o0 - tol_m) return false;
  }
  return true;
}

Eigen::Vector3d box_site(const ObjectShape& box, const Pose& X_WO,
                         const Eigen::Vector3d& opposition_W, const Eigen::Vector3d& approach_W,
                         const Eigen::Vector3d& hand_W, const SiteContext& ctx, bool* found) {
  const Eigen::Vector3d c = to_eigen(X_WO.p_m);
  if (found) *found = true;
  const Eigen::Vector3d n = approach_W.normalized();
  // The face axis most nearly perpendicular to the approach and the opposition axis.
  const Eigen::Matrix3d R = to_eigen(X_WO.q).toRotationMatrix();
  int k_best = 0;
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const double along = std::abs(R.col(k).dot(n)) + std::abs(R.col(k).dot(opposition_W));
    if (along < best) best = along, k_best = k;
  }
  Eigen::Vector3d u = R.col(k_best);
  if ((hand_W - c).dot(u) < 0) u = -u;  // t = (x − c)·u grows toward the hand
  const double r = ctx.digit_radius_m;
  double t_min = -1e300;  // the hand must lie beyond every blocking body
  bool blocked = false;
  for (const Neighbour& b : ctx.clear_of) {
    if (!touches(box, X_WO, *b.shape, b.X_WB, kTouch_m)) continue;
    if ((to_eigen(b.X_WB.p_m) - c).dot(n) > 0) continue;  // on the far side of the box
    blocked = true;
    t_min = std::max(t_min, interval(*b.shape, b.X_WB, u).second - c.dot(u) + r);
  }
  if (!blocked || t_min <= 0) return c;
  const double t_max = box.support_m(X_WO.q, u) - r;  // the digits still on the box
  if (t_min > t_max) {
    if (found) *found = false;
    return c;
  }
  return c + 0.5 * (t_min + t_max) * u;
}

double column_top_m(const ObjectShape& s, const Pose& X_WO, const Eigen::Vector3d& at_W,
                    const Eigen::Vector3d& up_W, double radius_m) {
  const Eigen::Vector3d u = up_W.normalized();
  if (s.kind() != physics::Shape::kMesh) return s.support_m(X_WO.q, u);
  const Eigen::Quaterniond q = to_eigen(X_WO.q);
  const Eigen::Vector3d c = to_eigen(X_WO.p_m);
  double top = -1e300;
  for (const Eigen::Vector3d& x : s.vertices_m()) {
    const Eigen::Vector3d d = c + q * x - at_W;
    if ((d - d.dot(u) * u).norm() < radius_m) top = std::max(top, (q * x).dot(u));
  }
  return top;
}

Eigen::Quaterniond turn_onto(const Eigen::Vector3d& a_W, const Eigen::Vector3d& o_W,
                             const Eigen::Vector3d& axis_W) {
  const Eigen::Vector3d a = a_W.normalized();
  Eigen::Vector3d o = o_W - o_W.dot(a) * a, v = axis_W - axis_W.dot(a) * a;
  if (o.norm() < 1e-9 || v.norm() < 1e-9) return Eigen::Quaterniond::Identity();
  if (v.dot(o) < 0) v = -v;
  return Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(o.cross(v).dot(a), o.dot(v)), a));
}

std::optional<MeshSite> mesh_site(const ObjectShape& mesh, const Pose& X_WO,
                                  const GripGeometry& grip, const Eigen::Quaterniond& R0,
                                  double margin_m, const SiteContext& ctx) {
  const Eigen::Quaterniond q = to_eigen(X_WO.q);
  const Eigen::Vector3d c = to_eigen(X_WO.p_m), up = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> v;  // vertices in W
  for (const Eigen::Vector3d& x : mesh.vertices_m()) v.push_back(c + q * x);
  if (v.empty() || mesh.triangles().empty()) return std::nullopt;
  double z_lo = 1e300, z_hi = -1e300;
  for (const Eigen::Vector3d& x : v) z_lo = std::min(z_lo, x.z()), z_hi = std::max(z_hi, x.z());
  double a_min = 1e300, tilt = 0;  // the path's narrowest aperture, its steepest axis
  for (int k = 0; k < GripGeometry::kSamples; ++k) {
    const double sk = static_cast<double>(k) / (GripGeometry::kSamples - 1);
    a_min = std::min(a_min, grip.aperture_m(sk));
    tilt = std::max(tilt, std::abs((R0 * grip.opposition_H(sk)).z()));
  }
  const double r = ctx.digit_radius_m, cos_cone = std::cos(std::atan(ctx.mu));
  const double reach_z = 0.5 * grip.aperture_m(0) * tilt + kStep_m;  // a tilted line's rise
  // Whether the vertical line up from p meets the mesh.
  auto covered = [&](const Eigen::Vector3d& p) {
    for (const auto& t : mesh.triangles()) {
      const auto h = cross(p, up, v[t[0]], v[t[1]], v[t[2]]);
      if (h && h->t > 0) return true;
    }
    return false;
  };
  std::vector<const std::array<uint32_t, 3>*> slab, band;  // near the height z; the line
  // The outermost hits of the line p + t·d with the band's triangles.
  auto cut = [&](const Eigen::Vector3d& p,
                 const Eigen::Vector3d& d) -> std::optional<std::pair<Hit, Hit>> {
    std::optional<Hit> lo, hi;
    for (const auto* t : band) {
      const auto h = cross(p, d, v[(*t)[0]], v[(*t)[1]], v[(*t)[2]]);
      if (!h) continue;
      if (!lo || h->t < lo->t) lo = h;
      if (!hi || h->t > hi->t) hi = h;
    }
    if (!lo) return std::nullopt;
    return std::pair{*lo, *hi};
  };
  // The candidate lines: heights iz, headings k (k + 36 is the same line reversed, its
  // offset negated) from the object's own heading and lateral offsets id from the centre of
  // mass, so that an object moved and turned on the table is cut by the same lines in its frame.
  const double yaw = heading_rad(q);
  double radius = 0;
  for (const Eigen::Vector3d& x : v)
    radius = std::max(radius, std::hypot(x.x() - c.x(), x.y() - c.y()));
  const int nz = static_cast<int>((z_hi - z_lo - 2 * r) / kStep_m) + 1, nk = 36;
  const int nd = 2 * static_cast<int>(radius / kStep_m) + 1;
  if (nz <= 0) return std::nullopt;
  struct Cell {
    bool ok = false;  // fits and antipodal
    double w = 0, s_pre = 0, cost = 0;
    Eigen::Vector3d centre, h, c0, c1;
    Eigen::Quaterniond turn;
  };
  std::vector<Cell> cells(static_cast<size_t>(nz * nk * nd));
  auto at = [&](int iz, int k, int id) -> const Cell* {
    if (iz < 0 || iz >= nz) return nullptr;
    if (k < 0 || k >= nk) k = (k + nk) % nk, id = nd - 1 - id;  // the reversed heading
    if (id < 0 || id >= nd) return nullptr;
    return &cells[static_cast<size_t>((iz * nk + k) * nd + id)];
  };
  for (int iz = 0; iz < nz; ++iz) {
    const double z = z_lo + r + iz * kStep_m;
    slab.clear();
    for (const auto& t : mesh.triangles()) {
      const double lo = std::min({v[t[0]].z(), v[t[1]].z(), v[t[2]].z()});
      const double hi = std::max({v[t[0]].z(), v[t[1]].z(), v[t[2]].z()});
      if (lo <= z + reach_z && hi >= z - reach_z) slab.push_back(&t);
    }
    for (int k = 0; k < nk; ++k) {
      const double th = yaw + k * kAxisStep_rad;
      const Eigen::Vector3d h(std::cos(th), std::sin(th), 0), p_dir = up.cross(h);
      std::vector<std::pair<double, double>> span;  // each slab triangle's extent along p_dir
      for (const auto* t : slab) {
        const double a = (v[(*t)[0]] - c).dot(p_dir), b = (v[(*t)[1]] - c).dot(p_dir),
                     e = (v[(*t)[2]] - c).dot(p_dir);
        span.emplace_back(std::min({a, b, e}), std::max({a, b, e}));
      }
      for (int id = 0; id < nd; ++id) {
        const double d = (id - nd / 2) * kStep_m;
        const Eigen::Vector3d p = Eigen::Vector3d(c.x(), c.y(), z) + d * p_dir;
        band.clear();  // the lines below lie in the vertical plane at d
        for (size_t i = 0; i < slab.size(); ++i)
          if (span[i].first <= d && span[i].second >= d) band.push_back(slab[i]);
        // The horizontal section's width gives the preshape; the digits then oppose along the
        // hand's axis there, turned to head along h (it keeps its rise).
        const auto flat = cut(p, h);
        if (!flat) continue;
        const double s0 = preshape_s(grip, flat->second.t - flat->first.t, margin_m, 0);
        const Eigen::Quaterniond turn = turn_onto(up, R0 * grip.opposition_H(s0), h);
        const Eigen::Vector3d o = turn * R0 * grip.opposition_H(s0);
        const Eigen::Vector3d mid = p + 0.5 * (flat->first.t + flat->second.t) * h;
        const auto hits = cut(mid, o);
        if (!hits) continue;
        const auto& [lo, hi] = *hits;
        Cell& cell = cells[static_cast<size_t>((iz * nk + k) * nd + id)];
        cell.w = hi.t - lo.t;
        cell.s_pre = preshape_s(grip, cell.w, margin_m, 0);
        // Fits: the digits close on it, and the hand arrives open wider than it. Antipodal:
        // each contact's normal within the friction cone of the line (the outermost hits
        // enter and leave the mesh, whatever its triangles' winding).
        cell.ok = cell.w >= a_min && grip.aperture_m(cell.s_pre) >= cell.w &&
                  std::abs(lo.n.dot(o)) >= cos_cone && std::abs(hi.n.dot(o)) >= cos_cone;
        cell.centre = mid + 0.5 * (lo.t + hi.t) * o;
        cell.h = h;
        cell.turn = turn;
        cell.c0 = mid + (lo.t - r) * o;
        cell.c1 = mid + (hi.t + r) * o;
        cell.cost =
            (cell.centre - c).norm() + kTurnCost_m_rad * std::abs(Eigen::AngleAxisd(turn).angle());
      }
    }
  }
  // The site: the cheapest line whose neighbours within the user's errors (kRobust steps of
  // height, offset and heading) are sites too, reachable from above; a smaller neighbourhood if
  // none is.
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(cells.size()); ++i)
    if (cells[static_cast<size_t>(i)].ok) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return cells[static_cast<size_t>(a)].cost < cells[static_cast<size_t>(b)].cost;
  });
  for (int reach = kRobust; reach >= 0; --reach)
    for (const int i : order) {
      const int id = i % nd, k = (i / nd) % nk, iz = i / (nd * nk);
      bool all = true;
      for (int a = -reach; a <= reach && all; ++a)
        for (int b = -reach; b <= reach && all; ++b)
          for (int e = -reach; e <= reach && all; ++e) {
            const Cell* n = at(iz + a, k + b, id + e);
            all = n && n->ok;
          }
      if (!all) continue;
      const Cell& cell = cells[static_cast<size_t>(i)];
      const Eigen::Quaterniond R = cell.turn * R0;
      // The palm's face at the preshape above the mesh in its column.
      const Eigen::Vector3d palm =
          cell.centre - R * grip.centre_H(cell.s_pre) + R * grip.palm_face_H();
      if ((palm - c).z() < column_top_m(mesh, X_WO, palm, up, ctx.palm_half_breadth_m)) continue;
      // Each digit comes down outside its contact, and stays above the table.
      if (std::min(cell.c0.z(), cell.c1.z()) < z_lo + r || covered(cell.c0) || covered(cell.c1))
        continue;
      return MeshSite{cell.centre, cell.h, cell.w};
    }
  return std::nullopt;
}

}  // namespace tactus::users
