// The analysis library's limits (analysis.h, hull.h): force closure monotone in mu up to kMaxMu
// for every accepted number of edges, the volume's size limit, and no silent volume of 0.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "components/grasp/analysis.h"
#include "components/grasp/hull.h"

using namespace tactus;
using namespace tactus::grasp;

namespace {

const GraspObject kUnitSphere{{0, 0, 0}, 1.0};

// n contacts at random points of the unit sphere, pushing towards its centre, all with `mu`.
std::vector<GraspContact> sphere_grasp(std::mt19937_64& rng, int n, double mu) {
  std::normal_distribution<double> normal;
  std::vector<GraspContact> c;
  for (int i = 0; i < n; ++i) {
    double p[3] = {normal(rng), normal(rng), normal(rng)};
    const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& x : p) x /= length;
    c.push_back(GraspContact{{p[0], p[1], p[2]}, {-p[0], -p[1], -p[2]}, mu, {}});
  }
  return c;
}

// mu from 1e-3 to kMaxMu in steps of 10^(1/8).
std::vector<double> mu_sweep() {
  std::vector<double> mu;
  for (int e = -24; std::pow(10.0, e / 8.0) <= kMaxMu * (1 + 1e-12); ++e)
    mu.push_back(std::pow(10.0, e / 8.0));
  return mu;
}

bool closed_at(std::vector<GraspContact> c, double mu, int edges) {
  for (GraspContact& x : c) x.mu = mu;
  return force_closure(edge_wrenches(c, kUnitSphere, edges));
}

}  // namespace

TEST(GraspLimits, ThreeEquatorialContactsStayClosedUpToTheLargestMu) {
  // Closed for every mu > 0 (friction balances the radial pushes); the LP on raw wrenches lost
  // it at mu = 1000 (its absolute tolerances against entries of size mu).
  std::vector<GraspContact> c;
  for (int i = 0; i < 3; ++i) {
    const double phi = 2 * std::acos(-1.0) * i / 3;
    c.push_back(GraspContact{
        {std::cos(phi), std::sin(phi), 0}, {-std::cos(phi), -std::sin(phi), 0}, 0, {}});
  }
  for (const int edges : {kMinEdges, 8, kMaxEdges})
    for (const double mu : mu_sweep()) EXPECT_TRUE(closed_at(c, mu, edges)) << edges << " " << mu;
  EXPECT_EQ(mu_sweep().back(), kMaxMu);
}

TEST(GraspLimits, ForceClosureIsMonotoneInMuUpToTheLimit) {
  // A pyramid with a larger mu holds the one with a smaller mu (same t1): once closed, a grasp
  // stays closed as mu grows. 300 random grasps of 2 to 5 contacts per number of edges.
  const std::vector<double> sweep = mu_sweep();
  for (const int edges : {kMinEdges, 4, 8, kMaxEdges}) {
    std::mt19937_64 rng(static_cast<uint64_t>(edges));
    int closed_somewhere = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const std::vector<GraspContact> c = sphere_grasp(rng, 2 + trial % 4, 0);
      double first = 0;
      for (const double mu : sweep) {
        const bool closed = closed_at(c, mu, edges);
        if (first > 0) {
          ASSERT_TRUE(closed) << edges << " edges, trial " << trial << ": closed at mu " << first
                              << ", not at " << mu;
        } else if (closed) {
          first = mu;
          ++closed_somewhere;
        }
      }
    }
    EXPECT_GT(closed_somewhere, 150) << edges;  // the sweep tests something
  }
}

TEST(GraspLimits, TheVolumeTakesAtMostKMaxHullWrenches) {
  std::mt19937_64 rng(5);
  const std::vector<GraspContact> c = sphere_grasp(rng, 17, 0.5);  // 17 × 16 = 272 wrenches
  try {
    analyse(c, kUnitSphere, kMaxEdges);
    ADD_FAILURE() << "no error";
  } catch (const GraspInputError& e) {
    EXPECT_EQ(e.field(), "contacts");
    EXPECT_EQ(std::string(e.what()),
              "contacts: 17 contacts × 16 friction edges make 272 wrenches; the volume (a full "
              "6-D hull) takes at most 256: give fewer contacts or edges");
  }
  const GraspQuality without = analyse(c, kUnitSphere, kMaxEdges, false);
  EXPECT_TRUE(without.force_closure);
  EXPECT_EQ(without.volume, 0);
  const std::vector<GraspContact> most(c.begin(), c.begin() + 16);  // 256: accepted
  EXPECT_GT(analyse(most, kUnitSphere, kMaxEdges).volume, 0);
}

TEST(GraspLimits, EveryRankSixSetHasAPositiveVolume) {
  // Nearly flat hulls too: tiny friction (volume ~mu^2) and contacts far from the centre.
  std::mt19937_64 rng(9);
  int rank6 = 0;
  for (const double mu : {1e-7, 1e-3, 0.5, 5.0, kMaxMu})
    for (int n = 2; n <= 8; ++n) {
      const GraspQuality q = analyse(sphere_grasp(rng, n, mu), kUnitSphere, 8);
      if (q.rank < 6) continue;
      ++rank6;
      EXPECT_GT(q.volume, 0) << mu << " " << n;
    }
  EXPECT_GT(rank6, 25);
}
