// Grasp analysis: contact wrenches, force closure and the Ferrari–Canny epsilon of a grasp
// (the paper's section 3.1). Plain data in, plain data out; no schedule, no state, no clock.
//
// Frames and units. Everything is in one frame (the world frame W, or any frame: the results
// do not depend on which, see "Invariance"), positions in metres. A contact is a point p_m on
// the object's surface with a unit normal n pointing INTO the object (the direction in which
// the finger pushes) and a Coulomb friction coefficient mu ≥ 0 (hard finger: point contact
// with friction, no torsional friction).
//
// Friction pyramid. The cone {f : |f − (f·n)n| ≤ mu (f·n)} is replaced by the pyramid spanned
// by k edges, inscribed in the cone (conservative), each with normal component 1:
//
//   f_j = n + mu (cos θ_j t1 + sin θ_j t2),   θ_j = 2πj/k,  j = 0..k−1,   t2 = n × t1.
//
// With mu = 0 every edge is n (the k wrenches of the contact coincide). The pyramid's turn
// about n matters near the friction limit (a direction between two edges is outside the
// pyramid although inside the cone), so the first edge's tangent t1 is part of the input:
//   - GraspContact::t1 given: it is projected onto the tangent plane (t1 − (t1·n) n) and
//     normalised; it must not be parallel to n.
//   - t1 absent: t1 = normalise(n × e), e the world axis (x, y or z) least aligned with n,
//     i.e. the smallest |n_i|, ties to the lowest index i. For n = +z that is e = x, t1 = +y.
// Pyramids nest: with the same t1, the 2k-edge pyramid holds every edge of the k-edge one
// (θ_j = 2πj/k = 2π(2j)/(2k)), so its epsilon is never smaller.
//
// Wrenches. Each edge force f gives the wrench (force on the object, torque about its centre
// of mass, made dimensionless by the object's size):
//
//   w = [ f ; λ (d × f) ],   d = p_m − com_m,   λ = 1 / r,
//
// r = GraspObject::max_radius_m, the largest distance from the centre of mass to a vertex of
// the object (object_from_mesh computes both). The grasp wrench space (L1: total normal
// force at most 1) is conv(W), the convex hull of all N = contacts · k edge wrenches, in R⁶.
// Soft fingers (GraspContact::torsion_m = γ > 0; Murray, Li & Sastry 1994, §5.2): the contact
// also transmits a torque about n up to γ times its normal force; it adds the two wrenches
// [ n ; λ (d × n ± γ n) ] (the limit surface linearised at its torsion vertices, an inner
// approximation), so N = contacts · k + 2 · (soft contacts). Two opposed soft fingers can be
// force closed; two hard ones never are (the object turns about the line between them).
//
// Force closure ⇔ the origin lies strictly inside conv(W) ⇔ W spans R⁶ (rank 6) and some
// strictly positive combination Σ λ_i w_i is 0. force_closure() decides it exactly, cheaply
// enough for every physics step:
//   1. wrench_rank(): singular values of the 6×N matrix [w_1 … w_N] (Eigen JacobiSVD);
//      rank = number of σ_i > kRankTolerance · σ_max. Rank < 6 is never closed: this catches
//      two antipodal hard fingers (rank 5: no torque about the line through them), which a
//      joggled hull (qhull QJ) reports as closed with epsilon ~1e-11.
//   2. closure_margin(): the linear program
//        max t  subject to  Σ λ_i w_i = 0,  Σ λ_i = 1,  λ_i ≥ t ≥ 0,
//      solved by a dense two-phase simplex with Bland's rule (deterministic, cannot cycle),
//      7 rows, N + 1 columns (components/grasp/lp.h), on the wrenches scaled to unit length
//      (the LP's tolerances are absolute). Closed ⇔ rank 6 and t* > kClosureMargin.
//      Monotone in mu (a pyramid with a larger mu holds the smaller one); tests sweep mu up to
//      kMaxMu with up to kMaxEdges edges. Above about mu = 500 the LP's rounding starts to
//      lose closure, hence the limit (a real friction coefficient is below 10).
//      t* ≤ 1/N; t* = 0 when the origin is on the boundary of conv(W) (e.g. six frictionless
//      contacts: at least 7 are needed in 3-D).
// Cost (docs/performance.md): about 7 µs for 3 contacts × 8 edges, 12 µs for 5 × 8,
// 19 µs for 10 × 8 on the 2-core development machine.
//
// Epsilon (Ferrari–Canny) = the distance from the origin to the nearest facet of conv(W),
// the radius of the largest ball about the origin inside it: the smallest disturbance wrench
// (in the λ-scaled norm) that the grasp resists with unit total normal force. 0 if the grasp
// is not force closed. epsilon() computes it without the whole hull (components/grasp/
// nearest_facet.h): an expanding polytope inside conv(W) whose vertices are wrenches of W;
// each round takes its facet nearest the origin and adds the wrench furthest out along that
// facet's normal, until no wrench lies more than kFacetTolerance beyond it. Then that facet
// lies on a supporting hyperplane of conv(W) and no facet is nearer, so the result is the
// hull's epsilon to about kFacetTolerance (the tests hold it to the full qhull hull's value
// within 1e-9). Cost grows with how many hull facets lie about as near as the nearest one
// (about 90 ns per polytope facet made, nearest_facet.h): 39 / 160 / 1850 µs for 3 / 5 / 10
// contacts × 8 edges spread evenly over a sphere (the worst case measured; 380 / 2100 / 12500
// facets made), 25–35 / 50–75 / 300–400 µs on average over random sphere grasps; the full
// 6-D hull costs 2.3 / 9.6 / 35 ms (medians at load average 3.2 on the 2-core machine,
// docs/performance.md).
//
// Volume = the 6-D volume of conv(W) (0 if rank < 6), from a full qhull hull (components/
// grasp/hull.h: reentrant qhull_r, option Qt, never QJ, silent, one qhT per call). It costs
// the full hull; analyse() computes it only when asked.
//
// Invariance: moving contacts and centre of mass together by a rigid motion rotates forces
// and torques alike and leaves epsilon unchanged (for the default t1 only up to the pyramid's
// turn about each normal; give t1 with the contacts to move it along). Duplicating a contact
// changes nothing; adding a contact never lowers epsilon.
//
// Thread safety: every function is a pure function of its arguments; calls on different
// threads are independent (qhull gets its own qhT per call).
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/geometry/trimesh.h"

namespace tactus::grasp {

using Wrench = std::array<double, 6>;  // [force (1); λ · torque (1)], dimensionless

struct GraspContact {
  Vec3 p_m{};              // contact point on the object's surface
  Vec3 n{};                // unit normal, pointing into the object (the finger's push)
  double mu = 0;           // Coulomb friction coefficient, ≥ 0
  std::optional<Vec3> t1;  // the pyramid's first edge direction; absent: the default rule
  double torsion_m = 0;    // soft finger: the largest torque about n per newton of normal force
                           // (m, ≥ 0); 0: a hard finger (no torsional friction)
};

struct GraspObject {
  Vec3 com_m{};             // centre of mass (the torque reference)
  double max_radius_m = 1;  // r: largest distance from com_m to a vertex of the object, > 0
};

// com_m from geometry::mass_properties (uniform density; the mesh must be closed with outward
// winding, else std::invalid_argument from there) and r = geometry::max_distance(mesh, com_m).
GraspObject object_from_mesh(const geometry::TriMesh& mesh);

// Bad input. field() names it as the JSON input of `tactus grasp` does: "friction_edges",
// "object.com", "object.max_radius", "contacts[I].position", "contacts[I].normal",
// "contacts[I].mu", "contacts[I].tangent"; problem() says what is wrong and what is expected;
// what() is "<field>: <problem>", e.g. "contacts[2].normal: not a unit vector (length 0.5);
// expected a unit vector pointing into the object".
class GraspInputError : public std::invalid_argument {
 public:
  GraspInputError(const std::string& field, const std::string& problem)
      : std::invalid_argument(field + ": " + problem), field_(field), problem_(problem) {}
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string field_, problem_;
};

inline constexpr int kMinEdges = 3;               // fewer edges span no pyramid
inline constexpr int kMaxEdges = 16;              // more only costs time (the pyramid is the cone)
inline constexpr double kMaxMu = 100;             // the LP is tested monotone in mu up to here
inline constexpr double kUnitTolerance = 1e-6;    // | |n| − 1 | allowed; n is renormalised
inline constexpr double kRankTolerance = 1e-10;   // σ_i > kRankTolerance · σ_max counts
inline constexpr double kClosureMargin = 1e-12;   // LP optimum t* above this: closed
inline constexpr double kFacetTolerance = 1e-12;  // epsilon(): stop when nothing lies further
                                                  // out than this (times max |w_i|)
inline constexpr double kMinHullEpsilon = 1e-10;  // full_hull(): closed needs epsilon above

// Throws GraspInputError unless: kMinEdges ≤ edges ≤ kMaxEdges; object.com_m finite;
// object.max_radius_m finite and > 0; per contact p_m finite, n finite with
// | |n| − 1 | ≤ kUnitTolerance, 0 ≤ mu ≤ kMaxMu, t1 (if given) finite and not parallel to
// n (its tangent part longer than 1e-6 times its length). Contacts are checked in order.
void validate(const std::vector<GraspContact>& contacts, const GraspObject& object, int edges);

// The t1 the pyramid of `c` uses (unit, ⊥ n): the given one projected and normalised, or the
// default rule above. c must be valid.
Vec3 first_tangent(const GraspContact& c);

// All N wrenches, contact by contact: edge j = 0..edges−1 within each, then a soft contact's
// two torsion wrenches (+γ, −γ). Validates first (GraspInputError).
std::vector<Wrench> edge_wrenches(const std::vector<GraspContact>& contacts,
                                  const GraspObject& object, int edges);

// Rank of the 6×N matrix of the wrenches (0 for none), tolerance kRankTolerance.
int wrench_rank(const std::vector<Wrench>& w);

// The LP optimum t* (≥ 0, ≤ 1/N) if the origin is in conv(w); nullopt if it is outside (or
// w is empty). Does not check the rank.
std::optional<double> closure_margin(const std::vector<Wrench>& w);

// Force closure: wrench_rank(w) == 6 and closure_margin(w scaled to unit wrenches) >
// kClosureMargin.
bool force_closure(const std::vector<Wrench>& w);

// Ferrari–Canny epsilon of conv(w): 0 unless force_closure(w), else the nearest facet's
// distance by the expanding polytope.
double epsilon(const std::vector<Wrench>& w);
// epsilon(w) of a w already known to be force closed (force_closure(w) true), without deciding
// closure again: the same value (the classifier decides closure first).
double closed_epsilon(const std::vector<Wrench>& w);

struct GraspQuality {
  bool force_closure = false;
  double epsilon = 0;  // 0 if not force closed
  double volume = 0;   // 6-D volume of conv(W); 0 if rank < 6 or not computed
  int rank = 0;        // of the 6×N wrench matrix
  int wrenches = 0;    // N = contacts · edges (+ 2 per soft contact)
};

// Everything at once: edge_wrenches (validating), force_closure, epsilon, and, if
// `with_volume`, the volume from a full qhull hull (the expensive part: with_volume also
// requires contacts · edges ≤ kMaxHullWrenches, components/grasp/hull.h, else
// GraspInputError for "contacts"). A rank-6 wrench set whose hull qhull cannot build even
// joggled is a std::runtime_error, never a volume of 0.
GraspQuality analyse(const std::vector<GraspContact>& contacts, const GraspObject& object,
                     int edges, bool with_volume = true);

}  // namespace tactus::grasp
