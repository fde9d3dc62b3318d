// OdeWorld's collision (ode_world.h): the broad phase over the geoms in scene order and the near
// callback, collide(), which turns each overlapping pair's ODE contacts into raw_ (which pairs
// collide, which only sense, a hand's margin and its mesh contacts, the deepest max_contacts in
// canonical order).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "components/physics/mesh_hand_contact.h"
#include "components/physics/ode_world.h"

namespace tactus::physics {
namespace {

// Bodies whose bounding boxes come this close are neighbours in a stack's height
// (classify_islands).
constexpr double kNear_m = 1e-3;
// How many contacts a hand-mesh pair asks ODE for before keeping the pair's max_contacts.
constexpr int kMeshCandidates = 64;

}  // namespace

void OdeWorld::collide(dGeomID a, dGeomID b) {
  const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (!ba && !bb) return;  // static against static
  const int ia = static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(a)));
  const int ib = static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(b)));
  const bool ka = !ba || dBodyIsKinematic(ba), kb = !bb || dBodyIsKinematic(bb);
  // Nothing dynamic: no force can result. A hand body touching other geometry is still felt:
  // its contacts are reported without a contact joint; hand bodies among themselves are not.
  // Pairs switched off at run time are felt the same way: reported, pushing nothing.
  const size_t pair_index = static_cast<size_t>(ia) * geoms_.size() + static_cast<size_t>(ib);
  if (excluded_[pair_index]) return;
  // Bodies of hands never collide with each other, kinematic (below) or simulated.
  if (hand_body_[static_cast<size_t>(ia)] && hand_body_[static_cast<size_t>(ib)]) return;
  if (ka && kb &&
      (region_[static_cast<size_t>(ia)] >= 0) == (region_[static_cast<size_t>(ib)] >= 0))
    return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  const bool sense_only = (ka && kb) || unpushed_[pair_index];
  const dGeomID exact_a = exact_[static_cast<size_t>(ia)],
                exact_b = exact_[static_cast<size_t>(ib)];
  const double margin_m = exact_a || exact_b ? params_.hand_margin_m : 0.0;
  // A grown hand geom against a mesh: ODE's depth less the growth is the hand's own on faces
  // and edges, but a triangle the capsule crosses can give a depth far beyond the overlap (a
  // 12.6 mm contact beside 0.8 mm ones, traced on the bunny), which kicks the object, and an
  // internal edge of a flat part a tilted axis. Each contact's depth is at most the exact
  // geom's overlap with its triangle along the normal or the face normal (mesh_hand_contact.h),
  // the contact taking the axis of the least; a triangle the hand's core lies behind (the far
  // side of a thin part: a 12.4 mm contact on a held bunny) is left out.
  const bool mesh_a = dGeomGetClass(a) == dTriMeshClass, mesh_b = dGeomGetClass(b) == dTriMeshClass;
  const dGeomID hand_exact = mesh_b ? exact_a : mesh_a ? exact_b : nullptr;
  const Material& m = pair(ia, ib);
  // ODE's trimesh colliders stop at the buffer's size, in the order they meet triangles: a
  // grown geom meets many, so a hand-mesh pair asks for kMeshCandidates and keeps the deepest.
  const int wanted = hand_exact ? std::max(m.max_contacts, kMeshCandidates) : m.max_contacts;
  scratch_.resize(static_cast<size_t>(wanted));
  const int n = dCollide(a, b, wanted, scratch_.data(), sizeof(dContactGeom));
  // Pairs arrive in canonical order (lower scene index first); within a pair, order the few
  // contacts by position, then depth.
  const size_t first = raw_.size();
  for (int k = 0; k < n; ++k) {
    dContactGeom cg = scratch_[static_cast<size_t>(k)];
    // ODE's cylinder-sphere test gives a NaN normal for a sphere whose centre lies on the
    // cylinder's axis inside it: a contact without a direction pushes nothing (and NaN in a
    // contact joint would end the step in ODE's abort), so it is left out.
    if (!std::isfinite(cg.normal[0] + cg.normal[1] + cg.normal[2] + cg.depth)) continue;
    if (cg.g1 != a) {  // keep the normal pointing from b into a
      std::swap(cg.g1, cg.g2);
      std::swap(cg.side1, cg.side2);
      for (int d = 0; d < 3; ++d) cg.normal[d] = -cg.normal[d];
    }
    if (margin_m > 0) cg.depth -= margin_m;
    if (hand_exact) {
      dVector3 u;  // from the mesh toward the hand: the normal points from b into a
      const double sign = mesh_b ? 1.0 : -1.0;
      for (int d = 0; d < 3; ++d) u[d] = sign * cg.normal[d];
      const AxisOverlap o =
          least_overlap(hand_exact, mesh_b ? cg.g2 : cg.g1, mesh_b ? cg.side2 : cg.side1, u);
      if (o.behind) continue;
      if (o.overlap_m < cg.depth) {  // NaN (no triangle): ODE's depth and normal
        cg.depth = o.overlap_m;
        for (int d = 0; d < 3; ++d) cg.normal[d] = sign * o.u[d];
      }
    }
    const bool speculative = margin_m > 0 && cg.depth < 0;
    if (speculative && sense_only) continue;  // pushes nothing and is not felt
    raw_.push_back({ia, ib, sense_only, cg, speculative});
  }
  const auto by_position = [](const RawContact& x, const RawContact& y) {
    for (int k = 0; k < 3; ++k)
      if (x.geom.pos[k] != y.geom.pos[k]) return x.geom.pos[k] < y.geom.pos[k];
    return x.geom.depth < y.geom.depth;
  };
  const auto pair_begin = raw_.begin() + static_cast<std::ptrdiff_t>(first);
  if (raw_.end() - pair_begin > m.max_contacts) {  // only the deepest max_contacts
    std::sort(pair_begin, raw_.end(), [&](const RawContact& x, const RawContact& y) {
      return x.geom.depth != y.geom.depth ? x.geom.depth > y.geom.depth : by_position(x, y);
    });
    raw_.erase(pair_begin + m.max_contacts, raw_.end());
  }
  std::sort(raw_.begin() + static_cast<std::ptrdiff_t>(first), raw_.end(), by_position);
  // ODE wakes bodies that touch awake dynamic bodies; a kinematic one must be done here.
  if (n > 0 && !sense_only && ba && bb && (dBodyIsKinematic(ba) || dBodyIsKinematic(bb))) {
    dBodyEnable(dBodyIsKinematic(ba) ? bb : ba);
    restart_window(static_cast<size_t>(dBodyIsKinematic(ba) ? ib : ia));
  }
}

void OdeWorld::broad_phase(int only) {
  raw_.clear();
  near_.clear();
  // Broad phase in scene order, lower index first: ODE's spaces reorder their geoms as they
  // move, and dCollide(a, b) and dCollide(b, a) can differ in the last bits, so the pair order
  // must not depend on the space's history (a restored checkpoint moves every body at once).
  const size_t n = geoms_.size(), nb = bodies_.size();
  const auto take = [&](size_t i) { return only < 0 || i >= nb || group_[i] == only; };
  size_t cursor = 0;  // in cached_pairs_
  if (only < 0) {
    mark_unmoved();
    next_pairs_.clear();
    next_raw_.clear();
  }
  aabb_.resize(n);
  for (size_t i = 0; i < n; ++i)
    if (take(i)) dGeomGetAABB(geoms_[i], aabb_[i].data());
  for (size_t i = 0; i < n; ++i) {
    if (!take(i)) continue;
    for (size_t j = i + 1; j < n; ++j) {
      if (!take(j)) continue;
      const auto& a = aabb_[i];
      const auto& b = aabb_[j];
      const auto apart = [&](double gap_m) {
        return a[0] > b[1] + gap_m || b[0] > a[1] + gap_m || a[2] > b[3] + gap_m ||
               b[2] > a[3] + gap_m || a[4] > b[5] + gap_m || b[4] > a[5] + gap_m;
      };
      if (apart(kNear_m)) continue;
      if (j < nb) near_.push_back({static_cast<int>(i), static_cast<int>(j)});
      if (!apart(0)) collide_pair(i, j, only < 0, cursor);
    }
  }
  if (only < 0) {
    std::swap(cached_pairs_, next_pairs_);
    std::swap(cached_raw_, next_raw_);
  }
}

void OdeWorld::mark_unmoved() {
  const size_t n = geoms_.size(), nb = bodies_.size();
  unmoved_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!cacheable_[i]) continue;
    if (i >= nb) {  // static geometry
      unmoved_[i] = 1;
      continue;
    }
    std::array<dReal, 15> pose;
    const dReal* p = dBodyGetPosition(bodies_[i]);
    const dReal* R = dBodyGetRotation(bodies_[i]);
    std::copy(p, p + 3, pose.begin());
    std::copy(R, R + 12, pose.begin() + 3);
    unmoved_[i] = std::memcmp(pose.data(), last_pose_[i].data(), sizeof pose) == 0;
    last_pose_[i] = pose;
  }
}

void OdeWorld::collide_pair(size_t i, size_t j, bool cache, size_t& cursor) {
  const size_t first = raw_.size();
  const bool keep = cache && cacheable_[i] && cacheable_[j];
  bool hit = false;
  if (keep && unmoved_[i] && unmoved_[j]) {
    const auto before = [&](const PairContacts& p) {
      return static_cast<size_t>(p.g1) < i ||
             (static_cast<size_t>(p.g1) == i && static_cast<size_t>(p.g2) < j);
    };
    while (cursor < cached_pairs_.size() && before(cached_pairs_[cursor])) ++cursor;
    if (cursor < cached_pairs_.size() && static_cast<size_t>(cached_pairs_[cursor].g1) == i &&
        static_cast<size_t>(cached_pairs_[cursor].g2) == j) {
      const PairContacts& p = cached_pairs_[cursor];
      raw_.insert(raw_.end(), cached_raw_.begin() + static_cast<std::ptrdiff_t>(p.begin),
                  cached_raw_.begin() + static_cast<std::ptrdiff_t>(p.end));
      hit = true;
    }
  }
  if (!hit) collide(geoms_[i], geoms_[j]);
  if (!keep) return;
  const auto begin = static_cast<uint32_t>(next_raw_.size());
  next_raw_.insert(next_raw_.end(), raw_.begin() + static_cast<std::ptrdiff_t>(first), raw_.end());
  next_pairs_.push_back(
      {static_cast<int>(i), static_cast<int>(j), begin, static_cast<uint32_t>(next_raw_.size())});
}

}  // namespace tactus::physics
