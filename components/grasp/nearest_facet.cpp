#include "components/grasp/nearest_facet.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Dense>

namespace tactus::grasp {
namespace {

using Point = std::array<double, 6>;

// Fixed evaluation order (no FMA contraction in this build): the same bits on every run.
double dot(const double* x, const double* y) {
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3] + x[4] * y[4] + x[5] * y[5];
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One facet: the plane first (the visibility test reads only a and b), then the combinatorics.
struct Facet {
  double a[6];    // outward unit normal
  double b;       // offset: a·x ≤ b on the polytope
  int stamp;      // the last round whose visibility search found this facet visible
  uint16_t v[6];  // vertex indices into the wrenches, ascending
  int nb[6];      // nb[k]: the facet (slot) across the ridge without v[k]
};

// A ridge of this round's new facets through the new vertex, keyed by its other four vertices
// (16 bits each): the two new facets that share it meet here. Open addressing, linear probing;
// an entry is occupied only if its round is the current one, so the table is never cleared.
struct RidgeEntry {
  uint64_t key = 0;
  int facet_ridge = -1;  // 8 · facet + ridge (the index of the vertex left out) of the first
                         // facet seen with this ridge; -1 once the second one has met it
  int round = -1;
};

// (visible facet, index of the horizon ridge in it, how far s is beyond it and beyond the
// hidden facet across that ridge)
struct HorizonRidge {
  int facet, k;
  double d_visible, d_hidden;
};

class Polytope {
 public:
  explicit Polytope(const std::vector<Wrench>& w) : p_(w.begin(), w.end()), used_(w.size(), 0) {
    for (const Point& x : p_) scale_ = std::max(scale_, std::sqrt(dot(x.data(), x.data())));
    tol_ = kFacetTolerance * scale_;
  }

  std::optional<double> run() {
    if (!start()) return std::nullopt;
    const int n = static_cast<int>(p_.size());
    for (int round = 0; round <= n; ++round) {
      const int nearest = nearest_slot();
      if (nearest < 0) return std::nullopt;  // no finite offset left: rounding broke P
      const Facet& f = facets_[nearest];
      int s = 0;
      double h = dot(f.a, p_[0].data());
      for (int i = 1; i < n; ++i) {
        const double d = dot(f.a, p_[i].data());
        if (d > h) {
          h = d;
          s = i;
        }
      }
      if (h - f.b <= tol_) return f.b;
      if (used_[s] || !add_point(s, nearest, h - f.b, round))
        return std::nullopt;  // rounding broke P
    }
    return std::nullopt;
  }

 private:
  // The facet with the smallest b, the lowest slot on ties: the least b by a scan of the dense
  // offsets (dead slots hold +inf) in four independent lanes, then the first slot holding it;
  // -1 if no offset is finite.
  int nearest_slot() const {
    const double* b = b_.data();
    const size_t m = b_.size();
    double lane[4] = {kInfinity, kInfinity, kInfinity, kInfinity};
    size_t i = 0;
    for (; i + 4 <= m; i += 4)
      for (int l = 0; l < 4; ++l) lane[l] = b[i + l] < lane[l] ? b[i + l] : lane[l];
    double least = std::min(std::min(lane[0], lane[1]), std::min(lane[2], lane[3]));
    for (; i < m; ++i) least = std::min(least, b[i]);
    if (!(least < kInfinity)) return -1;
    return static_cast<int>(std::find(b, b + m, least) - b);
  }

  // The initial simplex: 7 affinely independent wrenches, greedily spread, and its 7 facets
  // (facet m leaves out simplex vertex m, so the facet across its vertex simplex[q] is q).
  bool start() {
    const int n = static_cast<int>(p_.size());
    std::vector<double> norm(n);
    for (int i = 0; i < n; ++i) norm[i] = std::sqrt(dot(p_[i].data(), p_[i].data()));
    std::array<int, 7> simplex;
    const int first = static_cast<int>(std::max_element(norm.begin(), norm.end()) - norm.begin());
    simplex[0] = first;
    used_[first] = 1;
    using Vec6 = Eigen::Matrix<double, 6, 1>;
    std::array<Vec6, 6> basis;
    for (int k = 0; k < 6; ++k) {
      int best = -1;
      double best_norm = 0;
      Vec6 best_r;
      for (int i = 0; i < n; ++i) {
        Vec6 r = Vec6(p_[i].data()) - Vec6(p_[first].data());
        for (int pass = 0; pass < 2; ++pass)  // twice: Gram–Schmidt that stays orthogonal
          for (int j = 0; j < k; ++j) r -= basis[j].dot(r) * basis[j];
        if (r.norm() > best_norm) {
          best = i;
          best_norm = r.norm();
          best_r = r;
        }
      }
      if (best < 0 || best_norm <= 1e-9 * scale_) return false;
      basis[k] = best_r / best_norm;
      simplex[k + 1] = best;
      used_[best] = 1;
    }
    for (int i : simplex)
      for (int r = 0; r < 6; ++r) centre_[r] += p_[i][r] / 7.0;
    // One allocation of the facet slots for most grasps (1280 for 40 wrenches): a chain of
    // growing copies costs more in page faults than in copying.
    const size_t slots = std::min<size_t>(32 * p_.size(), size_t{1} << 16);
    facets_.reserve(slots);
    b_.reserve(slots);
    for (int m = 0; m < 7; ++m) {
      std::array<std::pair<int, int>, 6> vq;  // (vertex, simplex slot)
      for (int q = 0, k = 0; q < 7; ++q)
        if (q != m) vq[k++] = {simplex[q], q};
      std::sort(vq.begin(), vq.end());
      Facet f;
      for (int k = 0; k < 6; ++k) {
        f.v[k] = static_cast<uint16_t>(vq[k].first);
        f.nb[k] = vq[k].second;
      }
      f.stamp = -1;
      if (!plane_through_vertices(f)) return false;
      facets_.push_back(f);
      b_.push_back(f.b);
    }
    return true;
  }

  // f.a, f.b from f.v by a QR of the edges, oriented away from the centre.
  bool plane_through_vertices(Facet& f) const {
    using Vec6 = Eigen::Matrix<double, 6, 1>;
    Eigen::Matrix<double, 6, 5> edges;
    for (int k = 1; k < 6; ++k)
      edges.col(k - 1) = Vec6(p_[f.v[k]].data()) - Vec6(p_[f.v[0]].data());
    const Eigen::HouseholderQR<Eigen::Matrix<double, 6, 5>> qr(edges);
    const Vec6 a = qr.householderQ() * Vec6::Unit(5);
    for (int r = 0; r < 6; ++r) f.a[r] = a[r];
    f.b = dot(f.a, p_[f.v[0]].data());
    return orient(f);
  }

  // Flips f to face away from the centre; false if its plane passes (nearly) through it.
  bool orient(Facet& f) const {
    const double side = dot(f.a, centre_.data()) - f.b;
    if (std::abs(side) <= 1e-9 * scale_) return false;
    if (side > 0) {
      for (double& x : f.a) x = -x;
      f.b = -f.b;
    }
    return true;
  }

  double beyond(const Facet& f, int s) const { return dot(f.a, p_[s].data()) - f.b; }

  // Beneath–beyond: the facets that s is more than tol beyond (a connected set holding
  // `seed`, which s is d_seed beyond) give way to the cone from s over their horizon.
  bool add_point(int s, int seed, double d_seed, int round) {
    used_[s] = 1;
    visible_.assign(1, {seed, d_seed});
    facets_[seed].stamp = round;
    horizon_.clear();
    for (size_t i = 0; i < visible_.size(); ++i) {
      const auto [f, d_f] = visible_[i];
      for (int k = 0; k < 6; ++k) {
        const int g = facets_[f].nb[k];
        if (facets_[g].stamp == round) continue;
        const double d_g = beyond(facets_[g], s);
        if (d_g > tol_) {
          facets_[g].stamp = round;
          visible_.push_back({g, d_g});
        } else {
          horizon_.push_back({f, k, d_f, d_g});
        }
      }
    }
    if (horizon_.size() < 6) return false;  // the cone over a closed ridge cycle has ≥ 6
    // 5 ridges per new facet, each shared by two: 2.5 keys per new facet, at most 5/8 full.
    // This round uses the first `size` entries (small rounds stay in cache).
    const size_t size = std::bit_ceil(std::max<size_t>(64, 4 * horizon_.size()));
    if (table_.size() < size) table_.assign(std::max<size_t>(size, 1024), RidgeEntry{});
    const uint64_t mask = size - 1;
    const int shift = 64 - std::countr_zero(size);  // Fibonacci hashing: the top bits
    int unmatched = 0;
    for (const HorizonRidge& r : horizon_) {
      const Facet& old = facets_[r.facet];
      const int g = old.nb[r.k];
      // The horizon ridge: old's vertices without v[k], ascending; the new facet adds s.
      int u[5];
      for (int q = 0, j = 0; q < 6; ++q)
        if (q != r.k) u[j++] = old.v[q];
      Facet h;
      int at_s = 0;
      while (at_s < 5 && u[at_s] < s) ++at_s;
      for (int q = 0, j = 0; q < 6; ++q) h.v[q] = static_cast<uint16_t>(q == at_s ? s : u[j++]);
      h.nb[at_s] = g;
      h.stamp = -1;
      if (!pencil_plane(h, old, facets_[g], r.d_visible, r.d_hidden)) return false;
      const int link =
          static_cast<int>(std::find(facets_[g].nb, facets_[g].nb + 6, r.facet) - facets_[g].nb);
      if (link == 6) return false;
      const int id = store(h);  // may move facets_: `old` is not used below
      facets_[g].nb[link] = id;
      // The ridges of h through s: each leaves out one of the five vertices u[j].
      for (int j = 0; j < 5; ++j) {
        uint64_t key = 0;
        for (int q = 0; q < 5; ++q)
          if (q != j) key = key << 16 | static_cast<uint64_t>(u[q]);
        const int ridge = j < at_s ? j : j + 1;  // the index of u[j] in h.v
        uint64_t at = (key * 0x9E3779B97F4A7C15ull) >> shift;
        while (table_[at].round == round && table_[at].key != key) at = (at + 1) & mask;
        RidgeEntry& e = table_[at];
        if (e.round != round) {
          e = {key, 8 * id + ridge, round};
          ++unmatched;
        } else if (e.facet_ridge < 0) {
          return false;  // a third facet on one ridge: not a closed ridge cycle
        } else {
          facets_[e.facet_ridge / 8].nb[e.facet_ridge % 8] = id;
          facets_[id].nb[ridge] = e.facet_ridge / 8;
          e.facet_ridge = -1;
          --unmatched;
        }
      }
    }
    if (unmatched != 0) return false;
    for (const auto& [f, d] : visible_) {
      b_[f] = kInfinity;
      free_.push_back(f);
    }
    return true;
  }

  // Stores h in the slot of a facet that died in an earlier round, or a new one.
  int store(const Facet& h) {
    if (free_.empty()) {
      facets_.push_back(h);
      b_.push_back(h.b);
      return static_cast<int>(facets_.size()) - 1;
    }
    const int slot = free_.back();
    free_.pop_back();
    facets_[slot] = h;
    b_[slot] = h.b;
    return slot;
  }

  // The plane through the horizon ridge that `old` (visible) and `g` (not) share, and s: in
  // their pencil, d_old (g's plane) − d_g (old's plane), d = how far s is beyond each. Exact
  // by construction and well conditioned when s is nearly on g's plane; where the two
  // planes nearly cancel (a sharp ridge) the plane is taken through the vertices instead.
  bool pencil_plane(Facet& h, const Facet& old, const Facet& g, double d_old, double d_g) const {
    double length2 = 0;
    for (int r = 0; r < 6; ++r) {
      h.a[r] = d_old * g.a[r] - d_g * old.a[r];
      length2 += h.a[r] * h.a[r];
    }
    h.b = d_old * g.b - d_g * old.b;
    const double length = std::sqrt(length2);
    if (!(length > 1e-3 * (std::abs(d_old) + std::abs(d_g)))) return plane_through_vertices(h);
    const double inverse = 1 / length;
    for (double& x : h.a) x *= inverse;
    h.b *= inverse;
    return orient(h);
  }

  std::vector<Point> p_;
  std::vector<char> used_;
  std::vector<Facet> facets_;  // by slot; the neighbour links are slots
  std::vector<double> b_;      // b of the facet in each slot, +inf for a dead slot
  std::vector<int> free_;      // slots of dead facets
  std::vector<std::pair<int, double>> visible_;  // (facet, how far s is beyond it)
  std::vector<HorizonRidge> horizon_;
  std::vector<RidgeEntry> table_;
  Point centre_{};
  double scale_ = 0, tol_ = 0;
};

}  // namespace

std::optional<double> nearest_facet_distance(const std::vector<Wrench>& w) {
  if (w.size() < 7 || w.size() > kMaxExpandingWrenches) return std::nullopt;
  return Polytope(w).run();
}

}  // namespace tactus::grasp
