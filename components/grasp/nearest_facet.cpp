#include "grasp/nearest_facet.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>

#include <Eigen/Dense>

namespace tactus::grasp {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct Facet {
  std::array<int, 6> v;   // vertex indices into the wrenches, ascending
  std::array<int, 6> nb;  // nb[k]: the facet across the ridge without v[k]
  Vec6 a;                 // outward unit normal
  double b;               // offset: a·x ≤ b on the polytope
  bool alive = true;
  int stamp = -1;  // the round whose visibility search reached this facet
  int serial = 0;  // which facet made in this slot (slots of dead facets are reused)
};

// A ridge of a new facet that contains the new vertex: the ridge's other four vertices packed
// 16 bits each (by which the two new facets that share it meet), the facet and its slot.
struct OpenRidge {
  uint64_t key;
  int facet, slot;
  bool operator<(const OpenRidge& o) const { return key != o.key ? key < o.key : facet < o.facet; }
};

class Polytope {
 public:
  explicit Polytope(const std::vector<Wrench>& w) : used_(w.size(), false) {
    p_.reserve(w.size());
    for (const Wrench& x : w) {
      p_.push_back(Vec6(x.data()));
      scale_ = std::max(scale_, p_.back().norm());
    }
    tol_ = kFacetTolerance * scale_;
  }

  std::optional<double> run() {
    if (!start()) return std::nullopt;
    for (int round = 0; round <= static_cast<int>(p_.size()); ++round) {
      while (!current(queue_.top())) queue_.pop();
      const int nearest = queue_.top().slot;
      const Facet& f = facets_[nearest];
      int s = 0;
      double h = f.a.dot(p_[0]);
      for (size_t i = 1; i < p_.size(); ++i) {
        const double d = f.a.dot(p_[i]);
        if (d > h) {
          h = d;
          s = static_cast<int>(i);
        }
      }
      if (h - f.b <= tol_) return f.b;
      if (used_[s] || !add_point(s, nearest, round)) return std::nullopt;  // rounding broke P
    }
    return std::nullopt;
  }

 private:
  // The initial simplex: 7 affinely independent wrenches, greedily spread, and its 7 facets
  // (facet m leaves out simplex vertex m, so the facet across its vertex simplex[q] is q).
  bool start() {
    std::array<int, 7> simplex;
    int first = 0;
    for (size_t i = 1; i < p_.size(); ++i)
      if (p_[i].norm() > p_[first].norm()) first = static_cast<int>(i);
    simplex[0] = first;
    used_[first] = true;
    std::array<Vec6, 6> basis;
    for (int k = 0; k < 6; ++k) {
      int best = -1;
      double best_norm = 0;
      Vec6 best_r;
      for (size_t i = 0; i < p_.size(); ++i) {
        Vec6 r = p_[i] - p_[first];
        for (int pass = 0; pass < 2; ++pass)  // twice: Gram–Schmidt that stays orthogonal
          for (int j = 0; j < k; ++j) r -= basis[j].dot(r) * basis[j];
        if (r.norm() > best_norm) {
          best = static_cast<int>(i);
          best_norm = r.norm();
          best_r = r;
        }
      }
      if (best < 0 || best_norm <= 1e-9 * scale_) return false;
      basis[k] = best_r / best_norm;
      simplex[k + 1] = best;
      used_[best] = true;
    }
    centre_.setZero();
    for (int i : simplex) centre_ += p_[i] / 7.0;
    for (int m = 0; m < 7; ++m) {
      std::array<std::pair<int, int>, 6> vq;  // (vertex, simplex slot)
      for (int q = 0, k = 0; q < 7; ++q)
        if (q != m) vq[k++] = {simplex[q], q};
      std::sort(vq.begin(), vq.end());
      Facet f;
      for (int k = 0; k < 6; ++k) {
        f.v[k] = vq[k].first;
        f.nb[k] = vq[k].second;
      }
      if (!plane_through_vertices(f)) return false;
      queue(store(f));
    }
    return true;
  }

  // f.a, f.b from f.v by a QR of the edges, oriented away from the centre.
  bool plane_through_vertices(Facet& f) const {
    Eigen::Matrix<double, 6, 5> edges;
    for (int k = 1; k < 6; ++k) edges.col(k - 1) = p_[f.v[k]] - p_[f.v[0]];
    const Eigen::HouseholderQR<Eigen::Matrix<double, 6, 5>> qr(edges);
    f.a = qr.householderQ() * Vec6::Unit(5);
    f.b = f.a.dot(p_[f.v[0]]);
    return orient(f);
  }

  // Flips f to face away from the centre; false if its plane passes (nearly) through it.
  bool orient(Facet& f) const {
    const double side = f.a.dot(centre_) - f.b;
    if (std::abs(side) <= 1e-9 * scale_) return false;
    if (side > 0) {
      f.a = -f.a;
      f.b = -f.b;
    }
    return true;
  }

  struct Queued {
    double b;
    int slot, serial;
    bool operator>(const Queued& o) const { return b != o.b ? b > o.b : serial > o.serial; }
  };
  bool current(const Queued& q) const {
    return facets_[q.slot].alive && facets_[q.slot].serial == q.serial;
  }

  // Stores f in the slot of a facet that died in an earlier round, or a new one.
  int store(Facet f) {
    f.serial = ++serials_;
    if (free_.empty()) {
      facets_.push_back(f);
      return static_cast<int>(facets_.size()) - 1;
    }
    const int slot = free_.back();
    free_.pop_back();
    facets_[slot] = f;
    return slot;
  }
  void queue(int slot) { queue_.push({facets_[slot].b, slot, facets_[slot].serial}); }

  double beyond(const Facet& f, int s) const { return f.a.dot(p_[s]) - f.b; }

  // Beneath–beyond: the facets that s is more than tol beyond (a connected set holding
  // `seed`) give way to the cone from s over their horizon.
  bool add_point(int s, int seed, int round) {
    used_[s] = true;
    visible_.assign(1, seed);
    facets_[seed].stamp = round;
    horizon_.clear();
    for (size_t i = 0; i < visible_.size(); ++i) {
      const int f = visible_[i];
      for (int k = 0; k < 6; ++k) {
        const int g = facets_[f].nb[k];
        if (facets_[g].stamp == round) continue;
        if (beyond(facets_[g], s) > tol_) {
          facets_[g].stamp = round;
          visible_.push_back(g);
        } else {
          horizon_.push_back({f, k});
        }
      }
    }
    if (horizon_.size() < 6) return false;  // the cone over a closed ridge cycle has ≥ 6
    open_.clear();
    made_.clear();
    for (const auto& [f, k] : horizon_) {
      const Facet& old = facets_[f];
      const int g = old.nb[k];
      Facet h;
      h.v = old.v;
      h.v[k] = s;
      std::sort(h.v.begin(), h.v.end());
      const int at_s = static_cast<int>(std::find(h.v.begin(), h.v.end(), s) - h.v.begin());
      h.nb[at_s] = g;
      if (!pencil_plane(h, old, facets_[g], s)) return false;
      auto link = std::find(facets_[g].nb.begin(), facets_[g].nb.end(), f);
      if (link == facets_[g].nb.end()) return false;
      *link = -1;  // set below: store() may move the facets
      const int id = store(h);
      *std::find(facets_[g].nb.begin(), facets_[g].nb.end(), -1) = id;
      made_.push_back(id);
      for (int j = 0; j < 6; ++j) {
        if (j == at_s) continue;
        OpenRidge r{0, id, j};
        for (int q = 0; q < 6; ++q)
          if (q != j && q != at_s) r.key = r.key << 16 | static_cast<uint64_t>(h.v[q]);
        open_.push_back(r);
      }
    }
    std::sort(open_.begin(), open_.end());
    if (open_.size() % 2) return false;
    for (size_t i = 0; i < open_.size(); i += 2) {
      const OpenRidge &x = open_[i], &y = open_[i + 1];
      if (x.key != y.key || (i + 2 < open_.size() && open_[i + 2].key == x.key)) return false;
      facets_[x.facet].nb[x.slot] = y.facet;
      facets_[y.facet].nb[y.slot] = x.facet;
    }
    for (int f : visible_) {
      facets_[f].alive = false;
      free_.push_back(f);
    }
    for (int id : made_) queue(id);
    return true;
  }

  // The plane through the horizon ridge that `old` (visible) and `g` (not) share, and s: in
  // their pencil, d_old (g's plane) − d_g (old's plane), d = how far s is beyond each. Exact
  // by construction and well conditioned when s is nearly on g's plane; where the two
  // planes nearly cancel (a sharp ridge) the plane is taken through the vertices instead.
  bool pencil_plane(Facet& h, const Facet& old, const Facet& g, int s) const {
    const double d_old = beyond(old, s), d_g = beyond(g, s);
    h.a = d_old * g.a - d_g * old.a;
    h.b = d_old * g.b - d_g * old.b;
    const double length = h.a.norm();
    if (!(length > 1e-3 * (std::abs(d_old) + std::abs(d_g)))) return plane_through_vertices(h);
    h.a /= length;
    h.b /= length;
    return orient(h);
  }

  std::vector<Vec6> p_;
  std::vector<bool> used_;
  std::vector<Facet> facets_;  // by slot; the neighbour links are slots
  std::vector<int> free_;      // slots of dead facets
  int serials_ = 0;
  std::priority_queue<Queued, std::vector<Queued>, std::greater<>>
      queue_;  // smallest b first; entries of dead or replaced facets are skipped
  std::vector<int> visible_, made_;
  std::vector<std::pair<int, int>> horizon_;  // (visible facet, slot of the ridge)
  std::vector<OpenRidge> open_;
  Vec6 centre_ = Vec6::Zero();
  double scale_ = 0, tol_ = 0;
};

}  // namespace

std::optional<double> nearest_facet_distance(const std::vector<Wrench>& w) {
  if (w.size() < 7 || w.size() > kMaxExpandingWrenches) return std::nullopt;
  return Polytope(w).run();
}

}  // namespace tactus::grasp
