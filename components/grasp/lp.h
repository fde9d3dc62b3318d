// The force-closure linear program (analysis.h step 2), as a small dense simplex.
//
// For wrenches w_1..w_N (N ≥ 1) it solves
//
//   max t  subject to  Σ λ_i w_i = 0,  Σ λ_i = 1,  λ_i ≥ t ≥ 0,
//
// with λ_i = t + μ_i in the standard form  A x = b, x = (t, μ_1..μ_N) ≥ 0:
//
//   row r = 0..5:  (Σ_i w_i[r]) t + Σ_i w_i[r] μ_i = 0
//   row 6:                 N t + Σ_i μ_i       = 1
//
// Two phases on one tableau (7 rows, N + 1 + 7 columns, artificials in every row): phase 1
// minimises the sum of the artificials (feasible ⇔ the origin is in conv(w)); artificials left
// in the basis at level 0 are pivoted out, or their row dropped when it has no structural
// entry (a redundant row, when rank < 6); phase 2 maximises t. Both phases use Bland's rule
// (entering: the lowest-index column with a negative reduced cost; leaving: the lowest ratio,
// ties to the lowest-index basic variable), so the result is deterministic and the method
// cannot cycle. Tolerances are absolute, so force_closure() gives the program unit wrenches
// (scaling a wrench by a positive factor changes neither the rank nor whether the origin is
// inside the hull): a tableau entry counts as a pivot only above kPivotTolerance; reduced
// costs above −kCostTolerance count as optimal, and so does a negative one whose column has
// no pivot (rounding noise: neither phase is unbounded); phase 1 is feasible when the
// artificials' sum is at most kFeasibilityTolerance.
// Cost: O(pivots · 7 · N), a few µs for N = 40; no allocation besides the tableau.
#pragma once

namespace tactus::grasp {

inline constexpr double kPivotTolerance = 1e-11;
inline constexpr double kCostTolerance = 1e-12;
inline constexpr double kFeasibilityTolerance = 1e-10;

// closure_margin() (analysis.h) is this program; lp.cpp defines it. A run that has not ended
// after kMaxPivots pivots (it cannot happen in exact arithmetic) counts as infeasible.
inline constexpr int kMaxPivots = 10000;

}  // namespace tactus::grasp
