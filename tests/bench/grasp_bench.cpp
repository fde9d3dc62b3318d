// Grasp analysis cost for 3, 5 and 10 contacts × 8 friction edges (docs/performance.md;
// goals: the force-closure decision ≤ 50 µs and epsilon ≤ 500 µs at 5 × 8), next to a plain
// full-hull evaluation written here: what GraspIt! does — build the whole 6-D hull with qhull,
// read every facet's offset for epsilon and let qhull sum the volume.
//
// The grasps: n contacts at the points of a Fibonacci sphere (unit radius, normals inward,
// mu 0.6), all force closed. Each benchmark first checks that epsilon() equals the full hull's
// epsilon within 1e-9 (the test suite asserts the same over random grasps).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <numbers>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "components/grasp/analysis.h"

namespace tactus {
namespace {

std::vector<grasp::Wrench> fibonacci_grasp(int contacts) {
  std::vector<grasp::GraspContact> c;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < contacts; ++i) {
    const double z = 1 - (2 * i + 1.0) / contacts, rho = std::sqrt(1 - z * z);
    const Vec3 p{rho * std::cos(golden * i), rho * std::sin(golden * i), z};
    c.push_back({p, {-p[0], -p[1], -p[2]}, 0.6, std::nullopt});
  }
  return grasp::edge_wrenches(c, grasp::GraspObject{{0, 0, 0}, 1.0}, 8);
}

struct FullHull {
  double epsilon = 0, volume = 0;
  int facets = 0;
};

// The whole hull: qhull "Qt", then every facet (offset = −distance of the origin).
FullHull full_hull(const std::vector<grasp::Wrench>& w) {
  std::vector<coordT> points;
  for (const grasp::Wrench& x : w) points.insert(points.end(), x.begin(), x.end());
  static FILE* const devnull = std::fopen("/dev/null", "w");
  char options[] = "qhull Qt";
  qhT storage;
  qhT* qh = &storage;
  qh_zero(qh, devnull);
  FullHull out;
  if (!qh_new_qhull(qh, 6, static_cast<int>(w.size()), points.data(), False, options, devnull,
                    devnull)) {
    qh_getarea(qh, qh->facet_list);
    out.volume = qh->totvol;
    out.epsilon = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets {
      out.epsilon = std::min(out.epsilon, -facet->offset);
      ++out.facets;
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

bool checked(benchmark::State& state, const std::vector<grasp::Wrench>& w) {
  const double fast = grasp::epsilon(w), full = full_hull(w).epsilon;
  if (!grasp::force_closure(w) || !(std::abs(fast - full) <= 1e-9)) {
    state.SkipWithError("the grasp is not closed, or epsilon differs from the full hull");
    return false;
  }
  return true;
}

void BM_GraspForceClosureLp(benchmark::State& state) {
  const std::vector<grasp::Wrench> w = fibonacci_grasp(static_cast<int>(state.range(0)));
  if (!checked(state, w)) return;
  for (auto _ : state) benchmark::DoNotOptimize(grasp::force_closure(w));
  state.counters["wrenches"] = static_cast<double>(w.size());
}

void BM_GraspEpsilon(benchmark::State& state) {
  const std::vector<grasp::Wrench> w = fibonacci_grasp(static_cast<int>(state.range(0)));
  if (!checked(state, w)) return;
  for (auto _ : state) benchmark::DoNotOptimize(grasp::epsilon(w));
  state.counters["epsilon"] = grasp::epsilon(w);
}

void BM_GraspFullHull(benchmark::State& state) {
  const std::vector<grasp::Wrench> w = fibonacci_grasp(static_cast<int>(state.range(0)));
  if (!checked(state, w)) return;
  for (auto _ : state) benchmark::DoNotOptimize(full_hull(w));
  state.counters["facets"] = full_hull(w).facets;
}

BENCHMARK(BM_GraspForceClosureLp)->Arg(3)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GraspEpsilon)->Arg(3)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GraspFullHull)->Arg(3)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tactus
