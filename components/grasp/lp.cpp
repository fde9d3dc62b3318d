#include "components/grasp/lp.h"

#include <cmath>
#include <vector>

#include "components/grasp/analysis.h"

namespace tactus::grasp {
namespace {

constexpr int kRows = 7;

// The dense tableau: kRows constraint rows and the reduced-cost row z, each holding the
// structural columns, the artificials and the right-hand side (last).
class Tableau {
 public:
  explicit Tableau(const std::vector<Wrench>& w)
      : n_(static_cast<int>(w.size()) + 1), cols_(n_ + kRows + 1), t_((kRows + 1) * cols_, 0.0) {
    const int count = n_ - 1;
    for (int r = 0; r < 6; ++r) {
      double sum = 0;
      for (int i = 0; i < count; ++i) {
        at(r, 1 + i) = w[i][r];
        sum += w[i][r];
      }
      at(r, 0) = sum;
    }
    at(6, 0) = count;
    for (int i = 0; i < count; ++i) at(6, 1 + i) = 1;
    at(6, rhs()) = 1;
    for (int r = 0; r < kRows; ++r) {
      at(r, n_ + r) = 1;
      basis_[r] = n_ + r;
      active_[r] = true;
    }
  }

  // Phase 1: minimise the sum of the artificials. True if it reaches (about) 0.
  bool phase1() {
    for (int j = 0; j < cols_; ++j) {
      double s = 0;
      if (j < n_ || j == rhs())
        for (int r = 0; r < kRows; ++r) s -= at(r, j);
      at(kRows, j) = s;
    }
    if (!optimise()) return false;
    return -at(kRows, rhs()) <= kFeasibilityTolerance;
  }

  // Artificials still basic (at level 0) leave for the largest structural entry of their row;
  // a row without one is redundant and dropped.
  void drive_out_artificials() {
    for (int r = 0; r < kRows; ++r) {
      if (basis_[r] < n_) continue;
      int best = -1;
      for (int j = 0; j < n_; ++j)
        if (std::abs(at(r, j)) > kPivotTolerance &&
            (best < 0 || std::abs(at(r, j)) > std::abs(at(r, best))))
          best = j;
      if (best < 0) {
        active_[r] = false;
      } else {
        pivot(r, best);
      }
    }
  }

  // Phase 2: maximise t (minimise −t). The optimum t*, or nullopt if it did not finish.
  std::optional<double> phase2() {
    // z_j = c_j − Σ_r c_B(r) T[r][j] with c = (−1, 0, ...).
    for (int j = 0; j < cols_; ++j) {
      double z = j == 0 ? -1.0 : 0.0;
      for (int r = 0; r < kRows; ++r)
        if (active_[r] && basis_[r] == 0) z += at(r, j);
      at(kRows, j) = z;
    }
    if (!optimise()) return std::nullopt;
    for (int r = 0; r < kRows; ++r)
      if (active_[r] && basis_[r] == 0) return at(r, rhs());
    return 0.0;
  }

 private:
  double& at(int r, int j) { return t_[r * cols_ + j]; }
  int rhs() const { return cols_ - 1; }

  // Bland's rule until no reduced cost is negative. A column whose reduced cost is negative
  // but has no pivot above kPivotTolerance is rounding noise (neither program is unbounded:
  // t ≤ 1/N, the artificials ≥ 0), so it counts as optimal and the next column is tried.
  // False if the pivot budget ran out.
  bool optimise() {
    for (int pivots = 0; pivots < kMaxPivots; ++pivots) {
      int enter = -1, leave = -1;
      for (int j = 0; j < n_ && leave < 0; ++j) {
        if (!(at(kRows, j) < -kCostTolerance) || basic(j)) continue;
        enter = j;
        leave = leaving_row(j);
      }
      if (leave < 0) return true;
      pivot(leave, enter);
    }
    return false;
  }

  // The lowest ratio rhs / entry over the entries above kPivotTolerance, ties to the
  // lowest-index basic variable; -1 if there is none.
  int leaving_row(int enter) {
    int leave = -1;
    double best = 0;
    for (int r = 0; r < kRows; ++r) {
      if (!active_[r] || at(r, enter) <= kPivotTolerance) continue;
      const double ratio = at(r, rhs()) / at(r, enter);
      if (leave < 0 || ratio < best || (ratio == best && basis_[r] < basis_[leave])) {
        leave = r;
        best = ratio;
      }
    }
    return leave;
  }

  bool basic(int j) const {
    for (int r = 0; r < kRows; ++r)
      if (active_[r] && basis_[r] == j) return true;
    return false;
  }

  void pivot(int p, int e) {
    const double inv = 1.0 / at(p, e);
    for (int j = 0; j < cols_; ++j) at(p, j) *= inv;
    at(p, e) = 1;
    for (int r = 0; r <= kRows; ++r) {
      if (r == p || (r < kRows && !active_[r])) continue;
      const double f = at(r, e);
      if (f == 0) continue;
      for (int j = 0; j < cols_; ++j) at(r, j) -= f * at(p, j);
      at(r, e) = 0;
      // Rounding must not make a basic variable negative (it would break the ratio test).
      if (r < kRows && at(r, rhs()) < 0) at(r, rhs()) = 0;
    }
    basis_[p] = e;
  }

  int n_, cols_;
  std::vector<double> t_;
  int basis_[kRows];
  bool active_[kRows];
};

}  // namespace

std::optional<double> closure_margin(const std::vector<Wrench>& w) {
  if (w.empty()) return std::nullopt;
  Tableau tableau(w);
  if (!tableau.phase1()) return std::nullopt;
  tableau.drive_out_artificials();
  return tableau.phase2();
}

}  // namespace tactus::grasp
