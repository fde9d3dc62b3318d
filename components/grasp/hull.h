// The full convex hull of the wrenches with qhull: the volume of conv(W), and the reference
// for epsilon() (every facet read, as GraspIt! does).
//
// Reentrant qhull (libqhull_r, qh_new_qhull) with option "Qt" (triangulated output; qhull adds
// its exact pre-merges "Qx" in 6-D by itself). Only for rank 6: joggling ("QJ") would turn the
// flat hull of a rank-5 wrench set into a full-dimensional one holding the origin. If "Qt"
// fails on a rank-6 set (a precision error), the hull is built again joggled ("QJ": every
// coordinate moved by about 1e-11 of its size, so epsilon and volume change by about that);
// if that fails too, built is false. The origin is never added as a point. Each call has its own
// qhT and frees it; qhull's output and error streams go to a stream that discards everything, so
// nothing is printed and calls on different threads do not interfere. Deterministic (qhull uses no
// random numbers without option QR).
//
// facet->offset: qhull's hyperplane is normal·x + offset = 0 with the normal a unit vector
// pointing out of the hull, so a point inside has normal·x + offset < 0 and the origin's
// distance to the facet's plane is −offset (hull_test: the unit cube about its centre gives
// −0.5 on every facet).
// Cost: 2.2 / 6.6 / 34 ms for 24 / 40 / 80 wrenches on the development machine
// (docs/performance.md); it grows with the hull's facets, about N³: 0.5–1.1 s for 256 wrenches
// (16 × 16, 32 × 8, 85 × 3 contacts × edges, loaded machine), 2.4 s for 8 × 32, 21 s for
// 3 × 128. Hence kMaxHullWrenches, the most analyse() takes with the volume.
#pragma once

#include <vector>

#include "components/grasp/analysis.h"

namespace tactus::grasp {

inline constexpr size_t kMaxHullWrenches = 256;

struct HullMeasures {
  bool built = false;          // rank 6 and qhull succeeded (else the rest is 0 / false)
  bool joggled = false;        // built with "QJ" after "Qt" failed
  bool force_closure = false;  // built and epsilon > kMinHullEpsilon
  double epsilon = 0;          // min over facets of −offset if force closed, else 0
  double volume = 0;           // qhull's total volume (qh_getarea), 6-D
  int facets = 0;              // facets of the triangulated hull
};

HullMeasures full_hull(const std::vector<Wrench>& w);

}  // namespace tactus::grasp
