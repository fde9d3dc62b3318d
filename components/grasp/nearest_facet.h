// epsilon()'s method (analysis.h): the facet of conv(w) nearest the origin, without the rest
// of the hull — an expanding polytope (as in the EPA of collision detection) in R⁶.
//
// P is a simplicial polytope whose vertices are wrenches of w, so P ⊂ conv(w). It starts as a
// 6-simplex of 7 affinely independent wrenches chosen greedily (the longest wrench, then each
// time the one furthest from the affine hull of those chosen), and an interior point c (the
// simplex's centroid, inside P for good) orients every facet: outward unit normal a and
// offset b, a·x ≤ b on P, c strictly inside. Each round:
//   1. F = the facet with the smallest b (the first such in storage order);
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
// at near-coplanar wrenches), or a horizon that is not a closed ridge cycle, ends the method
// with nullopt; epsilon() then uses the full hull (hull.h), as it does for more than
// kMaxExpandingWrenches wrenches.
// Cost: O(rounds · N) for the support points, O(1) per facet visited or made (a new facet's
// plane comes from the pencil of the two planes at its horizon ridge, no QR), and a sort of
// the new facets' open ridges per round; 10–40 rounds and 300–1500 facets made for
// 5 contacts × 8 edges.
#pragma once

#include <optional>
#include <vector>

#include "grasp/analysis.h"

namespace tactus::grasp {

// Vertex indices are packed 16 bits each in ridge keys: more wrenches than this go to the
// full hull.
inline constexpr size_t kMaxExpandingWrenches = 65535;

// The distance from the origin to the nearest facet of conv(w). Requires the origin strictly
// inside conv(w) (force_closure(w)); otherwise the result means nothing.
std::optional<double> nearest_facet_distance(const std::vector<Wrench>& w);

}  // namespace tactus::grasp
