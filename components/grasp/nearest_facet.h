// epsilon()'s method (analysis.h): the facet of conv(w) nearest the origin, without the rest
// of the hull — an expanding polytope (as in the EPA of collision detection) in R⁶.
//
// P is a simplicial polytope whose vertices are wrenches of w, so P ⊂ conv(w). It starts as a
// 6-simplex of 7 affinely independent wrenches chosen greedily (the longest wrench, then each
// time the one furthest from the affine hull of those chosen), and an interior point c (the
// simplex's centroid, inside P for good) orients every facet: outward unit normal a and
// offset b, a·x ≤ b on P, c strictly inside. Each round:
//   1. F = the facet with the smallest b (the lowest slot on ties, see Implementation);
//   2. s = the wrench with the largest a·w_i (lowest index on ties), h = a·s;
//   3. if h − b ≤ tol (tol = kFacetTolerance · max |w_i|), stop: the hyperplane a·x = b + tol
//      bounds conv(w), and, as long as the origin is in P (b ≥ 0 on every facet), no point of
//      P's boundary — hence none of conv(w)'s — is nearer than b. Result: b.
//   4. otherwise add s: the facets with a·s − b > tol are removed (F among them), and each
//      ridge (5 vertices) that only one removed facet had is joined to s as a new facet.
// While the origin is outside P the smallest b is negative, and with the origin strictly
// inside conv(w) some wrench lies beyond that facet, so P grows until it holds the origin;
// the same rule then grows it towards the nearest facet. Every round adds an unused wrench, so
// there are at most N rounds. The result is conv(w)'s epsilon within tol plus rounding (tests:
// the full qhull hull's value within 1e-9).
//
// A new facet whose plane passes within 1e-9 · max |w_i| of c (a degenerate simplex: rounding
// at near-coplanar wrenches), a horizon that is not a closed ridge cycle, or no finite offset
// left (NaN from rounding), ends the method with nullopt; epsilon() then uses the full hull
// (hull.h), as it does for more than kMaxExpandingWrenches wrenches.
//
// Implementation. Facets live in slots of one array (a slot freed by a removed facet is reused
// by a later round's new facet), the plane (a, b) first, then the ascending vertex indices
// (16 bits each) and the six neighbour slots; a dense array holds every slot's b (+inf when
// free), so step 1 is a linear scan (lowest slot on ties). The visibility search keeps how far
// s is beyond each visible facet and each hidden one across the horizon, and a new facet's
// plane comes from the pencil of the two planes at its horizon ridge with those two numbers
// (no QR; one dot product with c to orient it). The new facets are joined to each other by an
// open-addressing hash table of their ridges through s (key: the other four vertices packed
// 16 bits each): each key must turn up exactly twice, else the horizon is not a closed ridge
// cycle. The table, the visible and horizon lists and the free slots are reused from round to
// round; nothing is allocated per round once they have grown. Deterministic: the same
// arithmetic in the same order on every run; the hash table only pairs ridges, and which
// facets pair up does not depend on where they land in it. Every call has its own state
// (thread-safe).
// Cost: O(N) per round for the support point, O(1) per facet visited or made, a scan of the
// slots per round; about 90 ns per facet made, with one allocation of the facet slots for most
// grasps (a chain of growing copies costs more in page faults than in copying). Evenly spread
// over a sphere (the worst case measured): 3 / 5 / 10 contacts × 8 edges take 12 / 26 / 62
// rounds and make 380 / 2100 / 12500 facets, about 30 / 145 / 1800 µs (epsilon() adds the
// force-closure LP; docs/performance.md).
#pragma once

#include <optional>
#include <vector>

#include "components/grasp/analysis.h"

namespace tactus::grasp {

// Vertex indices are stored and packed into ridge keys 16 bits each: more wrenches than this
// go to the full hull.
inline constexpr size_t kMaxExpandingWrenches = 65535;

// The distance from the origin to the nearest facet of conv(w). Requires the origin strictly
// inside conv(w) (force_closure(w)); otherwise the result means nothing.
std::optional<double> nearest_facet_distance(const std::vector<Wrench>& w);

}  // namespace tactus::grasp
