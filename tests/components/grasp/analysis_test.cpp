// Grasp analysis against analytic cases, theory, an independent brute-force hull and qhull.
#include "components/grasp/analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include <Eigen/Dense>

#include "components/grasp/hull.h"
#include "components/grasp/nearest_facet.h"

namespace tactus::grasp {
namespace {

constexpr double kPi = std::numbers::pi;
// epsilon() against the full qhull hull: the brief's requirement.
constexpr double kHullAgreement = 1e-9;
// The same quantity computed twice from the same wrenches in another order or frame: rounding
// only (the wrenches are O(1)).
constexpr double kRounding = 1e-12;

const GraspObject kUnitSphere{{0, 0, 0}, 1.0};

GraspContact contact(Vec3 p, Vec3 n, double mu, std::optional<Vec3> t1 = std::nullopt) {
  return GraspContact{p, n, mu, t1};
}

// A contact on the unit sphere at spherical angles (polar θ from +z, azimuth φ), pushing in.
GraspContact on_sphere(double theta, double phi, double mu) {
  const Vec3 p{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  return contact(p, {-p[0], -p[1], -p[2]}, mu);
}

std::vector<GraspContact> equatorial_three(double mu) {
  return {on_sphere(kPi / 2, 0, mu), on_sphere(kPi / 2, 2 * kPi / 3, mu),
          on_sphere(kPi / 2, 4 * kPi / 3, mu)};
}

// n contacts at uniformly random points of the unit sphere, normals inward.
std::vector<GraspContact> random_sphere_grasp(std::mt19937_64& rng, int n, double mu) {
  std::normal_distribution<double> normal;
  std::vector<GraspContact> c;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(normal(rng), normal(rng), normal(rng));
    p.normalize();
    c.push_back(contact({p.x(), p.y(), p.z()}, {-p.x(), -p.y(), -p.z()}, mu));
  }
  return c;
}

// n contacts at random points of the faces of the cube [−1, 1]³ with random inward-ish normals
// (within 60° of the face normal): an arbitrary object, not a symmetric one.
std::vector<GraspContact> random_box_grasp(std::mt19937_64& rng, int n, double mu) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> face(0, 5);
  std::vector<GraspContact> c;
  for (int i = 0; i < n; ++i) {
    const int f = face(rng), axis = f / 2;
    const double side = f % 2 ? -1.0 : 1.0;
    Eigen::Vector3d p(u(rng), u(rng), u(rng)), n(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
    p[axis] = side;
    n[axis] = -side;
    n.normalize();
    c.push_back(contact({p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, mu));
  }
  return c;
}

const GraspObject kCube{{0, 0, 0}, std::sqrt(3.0)};

// Seven frictionless contacts that hold the cube [−1, 1]³ in form closure (one on every face,
// off centre, and a second on +y; found by a search over the half-integer grid and confirmed
// here by the LP and by qhull).
std::vector<GraspContact> cube_form_closure() {
  return {contact({1, 0.5, 0.5}, {-1, 0, 0}, 0),  contact({-1, -0.5, -0.5}, {1, 0, 0}, 0),
          contact({-0.5, 1, 0.5}, {0, -1, 0}, 0), contact({-0.5, -1, 0}, {0, 1, 0}, 0),
          contact({0.5, 0, 1}, {0, 0, -1}, 0),    contact({-0.5, -0.5, -1}, {0, 0, 1}, 0),
          contact({0.5, 1, -0.5}, {0, -1, 0}, 0)};
}

// Epsilon by brute force, independent of qhull and of the expanding polytope: every 6-subset
// of affinely independent wrenches spans a hyperplane (through an SVD); it supports conv(w)
// if every wrench is on one side (within 1e-12); epsilon is the least distance from the
// origin to a supporting hyperplane that has the origin strictly on its inner side (−1 if
// some supporting hyperplane has the origin outside or on it, or there is none). C(N, 6) subsets:
// small N only.
double brute_force_epsilon(const std::vector<Wrench>& w) {
  const int n = static_cast<int>(w.size());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> pick{0, 1, 2, 3, 4, 5};
  while (true) {
    Eigen::MatrixXd e(5, 6);
    for (int k = 1; k < 6; ++k)
      for (int r = 0; r < 6; ++r) e(k - 1, r) = w[pick[k]][r] - w[pick[0]][r];
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(e, Eigen::ComputeFullV);
    if (svd.singularValues()[4] > 1e-9 * svd.singularValues()[0]) {
      const Eigen::Matrix<double, 6, 1> a = svd.matrixV().col(5);
      const double b = a.dot(Eigen::Matrix<double, 6, 1>(w[pick[0]].data()));
      int above = 0, below = 0;
      for (const Wrench& x : w) {
        const double d = a.dot(Eigen::Matrix<double, 6, 1>(x.data())) - b;
        above += d > 1e-12;
        below += d < -1e-12;
      }
      if (above == 0 || below == 0) {
        const double origin_inside = above == 0 ? b : -b;  // distance, positive if inside
        if (!(origin_inside > 1e-12)) return -1;
        best = std::min(best, origin_inside);
      }
    }
    int i = 5;
    while (i >= 0 && pick[i] == n - 6 + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (int j = i + 1; j < 6; ++j) pick[j] = pick[j - 1] + 1;
  }
  return std::isinf(best) ? -1 : best;
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
      .normalized()
      .toRotationMatrix();
}

Vec3 apply(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, const Vec3& p) {
  return to_vec3(r * to_eigen(p) + t);
}

// ---- Wrenches and conventions

TEST(GraspWrenches, EdgesFollowThePyramidFormulaAndTheDefaultTangent) {
  // n = −x: the least aligned axis is y (|n_y| = |n_z| = 0, lowest index), t1 = n × y = −z,
  // t2 = n × t1 = −y.
  const GraspContact c = contact({1, 0, 0}, {-1, 0, 0}, 0.5);
  const Vec3 t1 = first_tangent(c);
  EXPECT_NEAR(t1[0], 0, 1e-15);
  EXPECT_NEAR(t1[1], 0, 1e-15);
  EXPECT_NEAR(t1[2], -1, 1e-15);
  const std::vector<Wrench> w = edge_wrenches({c}, GraspObject{{0, 0, 0}, 2.0}, 4);
  ASSERT_EQ(w.size(), 4u);
  // Edge 0: f = n + mu t1 = (−1, 0, −0.5); d = (1, 0, 0); d × f = (0, 0.5, 0); λ = 1/2.
  const Wrench e0{-1, 0, -0.5, 0, 0.25, 0};
  // Edge 1 (θ = π/2): f = n + mu t2 = (−1, −0.5, 0); d × f = (0, 0, −0.5).
  const Wrench e1{-1, -0.5, 0, 0, 0, -0.25};
  for (int r = 0; r < 6; ++r) {
    EXPECT_NEAR(w[0][r], e0[r], 1e-15) << r;
    EXPECT_NEAR(w[1][r], e1[r], 1e-15) << r;
  }
}

TEST(GraspWrenches, GivenTangentIsProjectedAndNormalised) {
  const GraspContact c = contact({0, 0, 1}, {0, 0, -1}, 0.3, Vec3{2, 0, 5});
  const Vec3 t1 = first_tangent(c);
  EXPECT_NEAR(t1[0], 1, 1e-15);
  EXPECT_NEAR(t1[1], 0, 1e-15);
  EXPECT_NEAR(t1[2], 0, 1e-15);
}

TEST(GraspWrenches, FrictionlessEdgesAreAllTheNormal) {
  const std::vector<Wrench> w = edge_wrenches({contact({0, 1, 0}, {0, -1, 0}, 0)}, kUnitSphere, 8);
  for (const Wrench& x : w) EXPECT_EQ(x, (Wrench{0, -1, 0, 0, 0, 0}));
}

TEST(GraspWrenches, ObjectFromMeshUsesTheCentreOfMassAndTheFarthestVertex) {
  geometry::TriMesh cube{"cube", {}, {}};
  for (int i = 0; i < 8; ++i)  // the box [1, 3] × [0, 2] × [0, 4]
    cube.vertices.push_back({1.0 + 2 * (i & 1), 2.0 * ((i >> 1) & 1), 4.0 * ((i >> 2) & 1)});
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const GraspObject o = object_from_mesh(cube);
  EXPECT_NEAR(o.com_m[0], 2, 1e-12);
  EXPECT_NEAR(o.com_m[1], 1, 1e-12);
  EXPECT_NEAR(o.com_m[2], 2, 1e-12);
  EXPECT_NEAR(o.max_radius_m, std::sqrt(6.0), 1e-12);
}

// ---- Validation

TEST(GraspValidation, MessagesNameTheField) {
  auto message = [](std::vector<GraspContact> c, GraspObject o, int k) {
    try {
      validate(c, o, k);
    } catch (const GraspInputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::vector<GraspContact> c = equatorial_three(0.5);
  EXPECT_EQ(message(c, kUnitSphere, 8), "no error");
  EXPECT_EQ(message(c, kUnitSphere, 2),
            "friction_edges: got 2; expected 3 to 16 edges of the friction pyramid (8 is usual)");
  c[2].n = {-0.5, 0, 0};
  EXPECT_EQ(message(c, kUnitSphere, 8),
            "contacts[2].normal: not a unit vector (length 0.5); expected a unit vector pointing "
            "into the object");
  c[2].n = {0, 0, 0};
  EXPECT_EQ(message(c, kUnitSphere, 8),
            "contacts[2].normal: is zero; expected a unit vector pointing into the object");
  c = equatorial_three(0.5);
  c[1].mu = -0.1;
  EXPECT_EQ(message(c, kUnitSphere, 8),
            "contacts[1].mu: got -0.1; expected a friction coefficient from 0 (frictionless) to "
            "100");
  c[1].mu = 100.5;
  EXPECT_EQ(message(c, kUnitSphere, 8),
            "contacts[1].mu: got 100.5; expected a friction coefficient from 0 (frictionless) to "
            "100");
  c[1].mu = kMaxMu;
  EXPECT_EQ(message(c, kUnitSphere, kMaxEdges), "no error");
  c[1].mu = std::nan("");
  EXPECT_EQ(message(c, kUnitSphere, 8).substr(0, 19), "contacts[1].mu: got");
  c = equatorial_three(0.5);
  c[0] = contact({1, std::numeric_limits<double>::infinity(), 0}, {-1, 0, 0}, 0.5);
  EXPECT_EQ(message(c, kUnitSphere, 8),
            "contacts[0].position: not a finite vector (1, inf, 0); expected the contact point in "
            "metres");
  c[0] = contact({1, 0, 0}, {-1, 0, 0}, 0.5, Vec3{2, 0, 0});  // t1 along the normal
  EXPECT_EQ(message(c, kUnitSphere, 8),
            "contacts[0].tangent: is zero or parallel to the normal (-1, 0, 0); expected the "
            "first friction edge's direction, not parallel to the normal");
  EXPECT_EQ(message(equatorial_three(0.5), GraspObject{{0, 0, 0}, 0}, 8),
            "object.max_radius: got 0; expected the largest distance from the centre of mass to "
            "a vertex, in metres, finite and > 0");
  // Within kUnitTolerance the normal is accepted (and renormalised).
  c = equatorial_three(0.5);
  c[0].n[0] *= 1 + 0.5e-6;
  EXPECT_EQ(message(c, kUnitSphere, 8), "no error");
  EXPECT_THROW(edge_wrenches({contact({0, 0, 0}, {0, 0, 2}, 0)}, kUnitSphere, 8), GraspInputError);
}

// ---- Analytic and theoretical cases

TEST(GraspClosure, TwoAntipodalFrictionalContactsAreRankFiveAndNotClosed) {
  // The degenerate-hull trap: no torque about the line through the two contacts.
  const std::vector<GraspContact> c{on_sphere(kPi / 2, 0, 0.8), on_sphere(kPi / 2, kPi, 0.8)};
  const std::vector<Wrench> w = edge_wrenches(c, kUnitSphere, 8);
  EXPECT_EQ(wrench_rank(w), 5);
  EXPECT_FALSE(force_closure(w));
  EXPECT_EQ(epsilon(w), 0);
  const GraspQuality q = analyse(c, kUnitSphere, 8);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.rank, 5);
  EXPECT_EQ(q.epsilon, 0);
  EXPECT_EQ(q.volume, 0);
  EXPECT_EQ(q.wrenches, 16);
  EXPECT_FALSE(full_hull(w).force_closure);
}

TEST(GraspClosure, TwoAntipodalSoftFingersAreClosedWithFrictionAndTorsion) {
  // Soft fingers (torsion_m = γ): the two torsion wrenches of a contact at p = (1, 0, 0) with
  // n = (−1, 0, 0) on the unit sphere are [n ; ±γ n] (d × n = 0), after its 8 pyramid edges.
  // They resist the turn about the line between the fingers that two hard fingers cannot, so
  // with friction the pair is force closed; without friction nothing resists a sideways push.
  constexpr double kGamma = 0.01;
  std::vector<GraspContact> c{on_sphere(kPi / 2, 0, 0.8), on_sphere(kPi / 2, kPi, 0.8)};
  for (GraspContact& g : c) g.torsion_m = kGamma;
  const std::vector<Wrench> w = edge_wrenches(c, kUnitSphere, 8);
  ASSERT_EQ(w.size(), 20u);
  const Wrench plus{-1, 0, 0, -kGamma, 0, 0}, minus{-1, 0, 0, kGamma, 0, 0};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(w[8][k], plus[k], 1e-12) << k;
    EXPECT_NEAR(w[9][k], minus[k], 1e-12) << k;
  }
  EXPECT_EQ(wrench_rank(w), 6);
  EXPECT_TRUE(force_closure(w));
  EXPECT_GT(epsilon(w), 0);
  for (GraspContact& g : c) g.mu = 0;
  EXPECT_FALSE(force_closure(edge_wrenches(c, kUnitSphere, 8)));
  // A negative torsion is bad input, named.
  c[1].torsion_m = -1;
  EXPECT_THROW(edge_wrenches(c, kUnitSphere, 8), GraspInputError);
}

TEST(GraspClosure, ThreeEquatorialContactsCloseWithFrictionOnly) {
  const GraspQuality with = analyse(equatorial_three(0.5), kUnitSphere, 8);
  EXPECT_TRUE(with.force_closure);
  EXPECT_EQ(with.rank, 6);
  EXPECT_GT(with.epsilon, 1e-3);
  EXPECT_GT(with.volume, 0);
  const GraspQuality without = analyse(equatorial_three(0), kUnitSphere, 8);
  EXPECT_FALSE(without.force_closure);
  EXPECT_EQ(without.epsilon, 0);
  EXPECT_LT(without.rank, 6);  // all normals through the centre: no torque at all
}

TEST(GraspClosure, SixOrFewerFrictionlessContactsAreNeverClosed) {
  // One contact at the centre of every face of the cube: the normals pass through the centre.
  std::vector<GraspContact> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {1.0, -1.0}) {
      Vec3 p{0, 0, 0}, n{0, 0, 0};
      p[axis] = side;
      n[axis] = -side;
      faces.push_back(contact(p, n, 0));
    }
  EXPECT_FALSE(analyse(faces, kCube, 3).force_closure);
  // The form-closure configuration without any one of its seven contacts.
  for (int drop = 0; drop < 7; ++drop) {
    std::vector<GraspContact> c = cube_form_closure();
    c.erase(c.begin() + drop);
    const std::vector<Wrench> w = edge_wrenches(c, kCube, 3);
    EXPECT_FALSE(force_closure(w)) << drop;
    EXPECT_FALSE(full_hull(w).force_closure) << drop;
  }
  // Random ones on the box and on the sphere, 1 to 6 contacts.
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 6;
    const std::vector<Wrench> box = edge_wrenches(random_box_grasp(rng, n, 0), kCube, 4);
    EXPECT_FALSE(force_closure(box)) << trial;
    EXPECT_FALSE(full_hull(box).force_closure) << trial;
    const std::vector<Wrench> ball = edge_wrenches(random_sphere_grasp(rng, n, 0), kUnitSphere, 4);
    EXPECT_FALSE(force_closure(ball)) << trial;
  }
  // Any number on a sphere: no torque, rank ≤ 3.
  const std::vector<Wrench> many = edge_wrenches(random_sphere_grasp(rng, 30, 0), kUnitSphere, 4);
  EXPECT_LE(wrench_rank(many), 3);
  EXPECT_FALSE(force_closure(many));
}

TEST(GraspClosure, SevenFrictionlessContactsHoldACubeInFormClosure) {
  const std::vector<Wrench> w = edge_wrenches(cube_form_closure(), kCube, 3);
  EXPECT_EQ(wrench_rank(w), 6);
  EXPECT_TRUE(force_closure(w));
  const HullMeasures hull = full_hull(w);
  EXPECT_TRUE(hull.force_closure);
  EXPECT_NEAR(epsilon(w), hull.epsilon, kHullAgreement);
  // Seven distinct wrenches: conv is a 6-simplex, and brute force sees the same facets.
  EXPECT_NEAR(epsilon(w), brute_force_epsilon(edge_wrenches(cube_form_closure(), kCube, 3)),
              kHullAgreement);
}

TEST(GraspClosure, TwoHardFingersAreNeverClosed) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> mu(0, 2);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<Wrench> w = edge_wrenches(
        trial % 2 ? random_sphere_grasp(rng, 2, mu(rng)) : random_box_grasp(rng, 2, mu(rng)),
        trial % 2 ? kUnitSphere : kCube, 8);
    EXPECT_FALSE(force_closure(w)) << trial;
    EXPECT_FALSE(full_hull(w).force_closure) << trial;
  }
}

// ---- Epsilon: analytic values and an independent brute force

TEST(GraspEpsilon, AnalyticPolytopes) {
  // The cross-polytope conv{±e_i}: facets Σ s_i x_i = 1 (s ∈ {±1}⁶), distance 1/√6,
  // volume 2⁶/6!. The cube conv{±1}⁶: distance 1, volume 2⁶.
  std::vector<Wrench> cross, cube;
  for (int i = 0; i < 6; ++i)
    for (double s : {1.0, -1.0}) {
      Wrench x{};
      x[i] = s;
      cross.push_back(x);
    }
  for (int bits = 0; bits < 64; ++bits) {
    Wrench x;
    for (int i = 0; i < 6; ++i) x[i] = bits >> i & 1 ? 1.0 : -1.0;
    cube.push_back(x);
  }
  EXPECT_TRUE(force_closure(cross));
  EXPECT_NEAR(epsilon(cross), 1 / std::sqrt(6.0), kRounding);
  EXPECT_NEAR(full_hull(cross).epsilon, 1 / std::sqrt(6.0), kRounding);
  EXPECT_NEAR(full_hull(cross).volume, 64.0 / 720.0, kRounding);
  EXPECT_NEAR(epsilon(cube), 1, kRounding);
  EXPECT_NEAR(full_hull(cube).volume, 64, 1e-9);
  // Off centre the distance is to the nearest facet: the cube moved by 0.25 along x.
  for (Wrench& x : cube) x[0] += 0.25;
  EXPECT_NEAR(epsilon(cube), 0.75, kRounding);
}

TEST(GraspEpsilon, QhullOffsetIsMinusTheOriginsDistance) {
  // hull.h: facet->offset is −(distance of the origin) for outward unit normals. The unit
  // cube [−0.5, 0.5]⁶ about the origin: 0.5 to every facet, volume 1; moved so that the
  // origin is outside, it is not closed.
  std::vector<Wrench> cube;
  for (int bits = 0; bits < 64; ++bits) {
    Wrench x;
    for (int i = 0; i < 6; ++i) x[i] = bits >> i & 1 ? 0.5 : -0.5;
    cube.push_back(x);
  }
  HullMeasures m = full_hull(cube);
  EXPECT_TRUE(m.built);
  EXPECT_NEAR(m.epsilon, 0.5, kRounding);
  EXPECT_NEAR(m.volume, 1, 1e-12);
  for (Wrench& x : cube) x[3] += 0.75;
  m = full_hull(cube);
  EXPECT_TRUE(m.built);
  EXPECT_FALSE(m.force_closure);
  EXPECT_EQ(m.epsilon, 0);
  EXPECT_FALSE(force_closure(cube));
}

TEST(GraspEpsilon, MatchesABruteForceFacetEnumeration) {
  // Independent of qhull and of the expanding polytope (brute_force_epsilon above), on grasps
  // small enough to enumerate: 3 contacts × 4 edges (924 subsets).
  std::mt19937_64 rng(5);
  int closed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<Wrench> w = edge_wrenches(random_sphere_grasp(rng, 3, 0.7), kUnitSphere, 4);
    const double brute = brute_force_epsilon(w);
    if (!force_closure(w)) {
      EXPECT_LE(brute, 1e-9) << trial;
      continue;
    }
    ++closed;
    EXPECT_NEAR(epsilon(w), brute, kHullAgreement) << trial;
  }
  EXPECT_GE(closed, 10);
}

TEST(GraspEpsilon, LpAndHullAgreeAndFastEpsilonEqualsTheFullHull) {
  std::mt19937_64 rng(20240612);
  std::uniform_real_distribution<double> mu(0, 1);
  int closed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 9;
    const std::vector<Wrench> w =
        trial % 2 ? edge_wrenches(random_sphere_grasp(rng, n, mu(rng)), kUnitSphere, 8)
                  : edge_wrenches(random_box_grasp(rng, n, mu(rng)), kCube, 6);
    const HullMeasures hull = full_hull(w);
    ASSERT_EQ(force_closure(w), hull.force_closure) << trial;
    if (!hull.force_closure) continue;
    ++closed;
    // The expanding polytope itself, not its fallback to the full hull.
    const std::optional<double> fast = nearest_facet_distance(w);
    ASSERT_TRUE(fast.has_value()) << trial;
    EXPECT_NEAR(*fast, hull.epsilon, kHullAgreement) << trial;
    EXPECT_NEAR(epsilon(w), hull.epsilon, kHullAgreement) << trial;
  }
  EXPECT_GE(closed, 100);  // both outcomes are well represented
  EXPECT_LE(closed, 250);
}

TEST(GraspEpsilon, ClosedEpsilonIsEpsilonOfAClosedGrasp) {
  // The classifier decides closure first and then asks closed_epsilon: bit for bit epsilon().
  std::mt19937_64 rng(18);
  int closed = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::vector<Wrench> w =
        edge_wrenches(random_sphere_grasp(rng, 3 + trial % 5, 0.8), kUnitSphere, 8);
    if (!force_closure(w)) continue;
    ++closed;
    EXPECT_EQ(closed_epsilon(w), epsilon(w)) << trial;
  }
  EXPECT_GE(closed, 20);
}

// ---- Invariances

TEST(GraspEpsilon, InvariantUnderARigidMotionOfEverything) {
  // The first edge tangents move with the contacts (given explicitly), so the pyramids are the
  // same; only rounding differs.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<GraspContact> c = random_box_grasp(rng, 4, 0.6);
    for (GraspContact& x : c) x.t1 = first_tangent(x);
    const GraspObject o{{0.1, -0.2, 0.05}, 2.0};
    const double before = epsilon(edge_wrenches(c, o, 8));
    const Eigen::Matrix3d r = random_rotation(rng);
    const Eigen::Vector3d t(0.3, -1.5, 2.0);
    const Eigen::Vector3d zero(0, 0, 0);
    for (GraspContact& x : c) {
      x.p_m = apply(r, t, x.p_m);
      x.n = apply(r, zero, x.n);
      x.t1 = apply(r, zero, *x.t1);
    }
    const double after = epsilon(edge_wrenches(c, GraspObject{apply(r, t, o.com_m), 2.0}, 8));
    EXPECT_NEAR(after, before, kRounding) << trial;
  }
}

TEST(GraspEpsilon, DuplicatesChangeNothingAndMoreNeverLowersIt) {
  std::mt19937_64 rng(12);
  int compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<GraspContact> c = random_sphere_grasp(rng, 4, 0.5);
    const double base = epsilon(edge_wrenches(c, kUnitSphere, 4));
    if (base == 0) continue;
    ++compared;
    std::vector<GraspContact> twice = c;
    twice.push_back(c[1]);
    EXPECT_NEAR(epsilon(edge_wrenches(twice, kUnitSphere, 4)), base, kRounding) << trial;
    std::vector<GraspContact> more = c;
    more.push_back(random_sphere_grasp(rng, 1, 0.5)[0]);
    EXPECT_GE(epsilon(edge_wrenches(more, kUnitSphere, 4)), base - kRounding) << trial;
    // k → 2k and k → 3k with the same t1: every edge of the k-pyramid is an edge of the larger
    // one (θ = 2πj/k = 2π(2j)/(2k)), so the wrench set only grows. (k → k+1 does not nest.)
    EXPECT_GE(epsilon(edge_wrenches(c, kUnitSphere, 8)), base - kRounding) << trial;
    EXPECT_GE(epsilon(edge_wrenches(c, kUnitSphere, 12)), base - kRounding) << trial;
  }
  EXPECT_GE(compared, 10);
}

TEST(GraspEpsilon, PyramidOrientationDecidesNearTheFrictionLimit) {
  // Three contacts at 120° on a circle in z = 0, each normal turned by α from the radius in
  // the plane (a pinwheel), mu = 0.5, k = 4, tan α = 0.45: the balancing forces are radial,
  // at tan α = 0.45 from the normal in the plane. With t1 in the plane the pyramid reaches
  // mu = 0.5 there (closed); turned by π/4 about n it reaches only mu cos(π/4) = 0.354
  // (not closed). The cone holds it, and so does the 16-edge pyramid, one of whose edges is
  // then in the plane.
  auto pinwheel = [](bool turned) {
    std::vector<GraspContact> c;
    const double alpha = std::atan(0.45);
    for (int i = 0; i < 3; ++i) {
      const double phi = 2 * kPi * i / 3, a = phi + kPi + alpha;
      const Vec3 in_plane{-std::sin(a), std::cos(a), 0};
      const Vec3 t = turned ? Vec3{in_plane[0], in_plane[1], 1} : in_plane;  // 45° out of it
      c.push_back(
          contact({std::cos(phi), std::sin(phi), 0}, {std::cos(a), std::sin(a), 0}, 0.5, t));
    }
    return c;
  };
  const GraspQuality aligned = analyse(pinwheel(false), kUnitSphere, 4);
  const GraspQuality turned = analyse(pinwheel(true), kUnitSphere, 4);
  EXPECT_TRUE(aligned.force_closure);
  EXPECT_GT(aligned.epsilon, 0.01);
  EXPECT_FALSE(turned.force_closure);
  EXPECT_EQ(turned.epsilon, 0);
  EXPECT_TRUE(force_closure(edge_wrenches(pinwheel(true), kUnitSphere, kMaxEdges)));
}

// ---- Determinism and threads

TEST(GraspAnalysis, RepeatableAndThreadSafe) {
  std::mt19937_64 rng(13);
  const std::vector<GraspContact> c = random_box_grasp(rng, 6, 0.6);
  const GraspQuality first = analyse(c, kCube, 8);
  ASSERT_TRUE(first.force_closure);
  GraspQuality a, b;
  std::thread ta([&] {
    for (int i = 0; i < 20; ++i) a = analyse(c, kCube, 8);
  });
  std::thread tb([&] {
    for (int i = 0; i < 20; ++i) b = analyse(c, kCube, 8);
  });
  ta.join();
  tb.join();
  for (const GraspQuality& q : {a, b}) {
    EXPECT_EQ(q.force_closure, first.force_closure);
    EXPECT_EQ(q.epsilon, first.epsilon);  // bit for bit
    EXPECT_EQ(q.volume, first.volume);
    EXPECT_EQ(q.rank, first.rank);
  }
  EXPECT_EQ(analyse(c, kCube, 8, false).volume, 0);
  EXPECT_EQ(analyse(c, kCube, 8, false).epsilon, first.epsilon);
}

}  // namespace
}  // namespace tactus::grasp
