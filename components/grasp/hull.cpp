#include "components/grasp/hull.h"

#include <algorithm>
#include <csetjmp>
#include <cstdio>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace tactus::grasp {
namespace {

// A stream that swallows whatever qhull writes (glibc's fopencookie; FILE locks itself, so
// one stream serves every thread).
FILE* discarding_stream() {
  static FILE* const stream = [] {
    cookie_io_functions_t io{};
    io.write = [](void*, const char*, size_t size) -> ssize_t {
      return static_cast<ssize_t>(size);
    };
    return fopencookie(nullptr, "w", io);
  }();
  return stream;
}

// qh_getarea reports errors by longjmp to qh->errexit, which qh_new_qhull no longer guards:
// catch them here, where no C++ object with a destructor is alive.
bool compute_volume(qhT* qh) {
  qh->NOerrexit = False;
  if (setjmp(qh->errexit)) {
    qh->NOerrexit = True;
    return false;
  }
  qh_getarea(qh, qh->facet_list);
  qh->NOerrexit = True;
  return true;
}

// One qhull run with `options` ("qhull Qt" or "qhull QJ"); built is false if qhull failed.
HullMeasures hull_with(const std::vector<Wrench>& w, const char* options) {
  HullMeasures m;
  std::vector<coordT> points;
  points.reserve(w.size() * 6);
  for (const Wrench& x : w) points.insert(points.end(), x.begin(), x.end());
  char flags[16];
  std::snprintf(flags, sizeof flags, "%s", options);
  FILE* silent = discarding_stream();
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, silent);
  const int failed =
      qh_new_qhull(qh, 6, static_cast<int>(w.size()), points.data(), False, flags, silent, silent);
  if (!failed && compute_volume(qh)) {
    double nearest = 0;
    facetT* facet;
    FORALLfacets {
      nearest = m.facets == 0 ? -facet->offset : std::min(nearest, -facet->offset);
      ++m.facets;
    }
    m.built = true;
    m.volume = qh->totvol;
    m.force_closure = nearest > kMinHullEpsilon;
    m.epsilon = m.force_closure ? nearest : 0;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (!m.built) m = HullMeasures{};
  return m;
}

}  // namespace

HullMeasures full_hull(const std::vector<Wrench>& w) {
  if (wrench_rank(w) < 6) return HullMeasures{};
  HullMeasures m = hull_with(w, "qhull Qt");
  if (!m.built) {
    m = hull_with(w, "qhull QJ");
    m.joggled = m.built;
  }
  return m;
}

}  // namespace tactus::grasp
