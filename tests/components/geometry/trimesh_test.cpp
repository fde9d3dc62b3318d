// Mass properties and mesh checks against analytic answers. Tolerances are stated per test;
// exact formulas are computed to a few ulps, so the exact cases use 1e-12 relative.
#include "components/geometry/trimesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace tactus::geometry {
namespace {

using Mat3 = std::array<double, 9>;

// Axis-aligned box [lo, hi] with outward (counter-clockwise) triangles.
TriMesh box(const Vec3& lo, const Vec3& hi) {
  TriMesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(
        {(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  // Face with outward normal ±k: the other axes u = k+1, v = k+2 (u × v = k); corners in the
  // order (0,0) (1,0) (1,1) (0,1) in (u, v) turn counter-clockwise about +k.
  for (int k = 0; k < 3; ++k)
    for (int side = 0; side < 2; ++side) {
      const int u = (k + 1) % 3, v = (k + 2) % 3;
      const auto corner = [&](int cu, int cv) {
        return static_cast<uint32_t>((side << k) | (cu << u) | (cv << v));
      };
      const uint32_t q[4] = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
      if (side == 1) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
      } else {
        m.triangles.push_back({q[0], q[2], q[1]});
        m.triangles.push_back({q[0], q[3], q[2]});
      }
    }
  return m;
}

Mat3 rotation(Vec3 axis, double angle) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {t * x * x + c,     t * x * y - s * z, t * x * z + s * y, t * x * y + s * z, t * y * y + c,
          t * y * z - s * x, t * x * z - s * y, t * y * z + s * x, t * z * z + c};
}

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i * 3 + j] += a[i * 3 + k] * b[k * 3 + j];
  return r;
}

Mat3 transpose(const Mat3& a) {
  return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
}

void transform(TriMesh& m, const Mat3& r, const Vec3& t) {
  for (auto& v : m.vertices) {
    const Vec3 p = v;
    for (int i = 0; i < 3; ++i)
      v[i] = r[i * 3] * p[0] + r[i * 3 + 1] * p[1] + r[i * 3 + 2] * p[2] + t[i];
  }
}

std::string message(const TriMesh& m, double density) {
  try {
    mass_properties(m, density, m.name);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Icosahedron subdivided `levels` times, vertices on the sphere of radius r (inscribed).
TriMesh icosphere(int levels, double r) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  TriMesh m;
  m.name = "sphere";
  m.vertices = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  const auto project = [&](Vec3 v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return Vec3{r * v[0] / n, r * v[1] / n, r * v[2] / n};
  };
  for (auto& v : m.vertices) v = project(v);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    const auto middle = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3 &x = m.vertices[a], &y = m.vertices[b];
      m.vertices.push_back(project({x[0] + y[0], x[1] + y[1], x[2] + y[2]}));
      return mid[key] = static_cast<uint32_t>(m.vertices.size() - 1);
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& t : m.triangles) {
      const uint32_t a = middle(t[0], t[1]), b = middle(t[1], t[2]), c = middle(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles = std::move(next);
  }
  return m;
}

TEST(MassProperties, UnitCube) {
  // Exact to rounding: 1e-12 absolute.
  const auto p = mass_properties(box({0, 0, 0}, {1, 1, 1}), 1.0, "cube");
  EXPECT_NEAR(p.volume_m3, 1.0, 1e-12);
  EXPECT_NEAR(p.mass_kg, 1.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.com_m[i], 0.5, 1e-12);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(p.inertia[i * 3 + j], i == j ? 1.0 / 6 : 0.0, 1e-12);
}

TEST(MassProperties, RotatedTranslatedBox) {
  // a × b × c box of steel-like density, rotated about (1, 2, 3) by 0.7 rad and moved far
  // from the origin. Expect V = abc, COM = t, I = R diag((m/12)(b²+c²), ...) Rᵀ, all to 1e-10
  // relative (the mean-vertex reference point keeps the far offset from costing precision).
  const double a = 0.3, b = 0.2, c = 0.1, rho = 7800;
  TriMesh m = box({-a / 2, -b / 2, -c / 2}, {a / 2, b / 2, c / 2});
  const Mat3 r = rotation({1, 2, 3}, 0.7);
  const Vec3 t{5, -3, 2};
  transform(m, r, t);
  const auto p = mass_properties(m, rho, "box");
  const double mass = rho * a * b * c;
  EXPECT_NEAR(p.volume_m3, a * b * c, 1e-10 * a * b * c);
  EXPECT_NEAR(p.mass_kg, mass, 1e-10 * mass);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.com_m[i], t[i], 1e-10);
  const Mat3 d{mass / 12 * (b * b + c * c), 0, 0, 0, mass / 12 * (a * a + c * c), 0, 0, 0,
               mass / 12 * (a * a + b * b)};
  const Mat3 expected = mul(mul(r, d), transpose(r));
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(p.inertia[i], expected[i], 1e-10 * d[0]) << i;
}

TEST(MassProperties, Tetrahedron) {
  // Right tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), moved by t. V = 1/6, COM = t + 1/4,
  // about the COM (density 1): Ixx = 1/80, Ixy = 1/480 (from ∫x² = 1/60, ∫xy = 1/120 at the
  // right-angle corner). 1e-12 absolute.
  TriMesh m;
  m.name = "tetra";
  const Vec3 t{0.25, -1.5, 3};
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  transform(m, {1, 0, 0, 0, 1, 0, 0, 0, 1}, t);
  const auto p = mass_properties(m, 1.0, "tetra");
  EXPECT_NEAR(p.volume_m3, 1.0 / 6, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.com_m[i], t[i] + 0.25, 1e-12);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p.inertia[i * 3 + j], i == j ? 1.0 / 80 : 1.0 / 480, 1e-12) << i << j;
}

TEST(MassProperties, IcosphereConvergesToSolidSphere) {
  // Inscribed icospheres of radius r: the volume tends to 4/3 π r³ and each principal moment to
  // (2/5) M r² (M the polyhedron's own mass) from below, the error shrinking about 4× per
  // subdivision (it goes as the squared edge length). Stated bounds: level 5 (20480
  // triangles) within 0.1 % for the volume and 0.05 % for the moment; off-diagonal terms and
  // the COM within 1e-12 of zero relative to the scale.
  const double r = 0.04, rho = 1000;
  double last_v_err = 1, last_i_err = 1;
  for (int level = 1; level <= 5; ++level) {
    const auto p = mass_properties(icosphere(level, r), rho, "sphere");
    const double v_exact = 4.0 / 3.0 * M_PI * r * r * r;
    const double i_exact = 0.4 * p.mass_kg * r * r;
    const double v_err = (v_exact - p.volume_m3) / v_exact;
    const double i_err = (i_exact - p.inertia[0]) / i_exact;
    EXPECT_GT(v_err, 0) << level;  // inscribed: always smaller
    EXPECT_GT(i_err, 0) << level;
    EXPECT_LT(v_err, last_v_err / 3.5) << level;
    EXPECT_LT(i_err, last_i_err / 3.5) << level;
    last_v_err = v_err;
    last_i_err = i_err;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.com_m[k], 0, 1e-12 * r);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(p.inertia[k * 4], p.inertia[0], 1e-9 * p.inertia[0]);  // isotropic
    EXPECT_NEAR(p.inertia[1], 0, 1e-12 * p.inertia[0]);
    EXPECT_NEAR(p.inertia[2], 0, 1e-12 * p.inertia[0]);
    EXPECT_NEAR(p.inertia[5], 0, 1e-12 * p.inertia[0]);
    if (level == 5) {
      EXPECT_LT(v_err, 1e-3);  // measured 5.4e-4
      EXPECT_LT(i_err, 5e-4);  // measured 3.6e-4
    }
  }
}

TEST(MassProperties, InvertedWindingIsReported) {
  TriMesh m = box({0, 0, 0}, {1, 1, 1});
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(message(m, 1.0),
            "box: the volume is negative (-1 m^3): the winding is inverted (triangles must be "
            "counter-clockwise seen from outside)");
}

TEST(MassProperties, Errors) {
  TriMesh m = box({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(message(m, 0.0), "box: density must be positive and finite, got 0 kg/m^3");
  EXPECT_EQ(message(m, -2.5), "box: density must be positive and finite, got -2.5 kg/m^3");
  EXPECT_EQ(message(m, std::numeric_limits<double>::infinity()),
            "box: density must be positive and finite, got inf kg/m^3");

  TriMesh empty;
  empty.name = "nothing";
  EXPECT_EQ(message(empty, 1.0), "nothing: no triangles");

  TriMesh bad_index = m;
  bad_index.triangles[3][1] = 8;
  EXPECT_EQ(message(bad_index, 1.0),
            "box: triangle 3 has vertex index 8 out of range (8 vertices)");

  TriMesh nan = m;
  nan.vertices[2][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(nan, 1.0), "box: vertex 2 has a non-finite coordinate (0, nan, 0)");
  TriMesh inf = m;
  inf.vertices[7][2] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(inf, 1.0), "box: vertex 7 has a non-finite coordinate (1, 1, -inf)");

  // A flat, two-sided square encloses nothing.
  TriMesh flat;
  flat.name = "flat";
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  EXPECT_EQ(message(flat, 1.0), "flat: the volume is zero: the mesh does not enclose a solid");

  // Coordinates so large that the volume overflows.
  TriMesh huge = box({0, 0, 0}, {1e120, 1e120, 1e120});
  EXPECT_EQ(message(huge, 1.0), "box: the volume is not finite (inf m^3)");
}

TEST(MassProperties, DegenerateTrianglesAddNothing) {
  TriMesh m = box({0, 0, 0}, {2, 1, 1});
  m.vertices.push_back({1, 0, 0});   // 8: the middle of the edge 0-1
  m.triangles.push_back({0, 0, 1});  // repeated index
  m.triangles.push_back({0, 8, 1});  // collinear
  EXPECT_EQ(mesh_problems(m).size(), 2u);
  const auto p = mass_properties(m, 1.0, "box");
  EXPECT_NEAR(p.volume_m3, 2.0, 1e-12);
}

TEST(MeshProblems, CleanMeshHasNone) {
  EXPECT_TRUE(mesh_problems(box({0, 0, 0}, {1, 2, 3})).empty());
}

TEST(MeshProblems, EachKindWithItsMessage) {
  TriMesh empty;
  EXPECT_EQ(mesh_problems(empty), std::vector<std::string>{"no triangles"});

  TriMesh m = box({0, 0, 0}, {1, 1, 1});
  m.triangles.push_back({0, 1, 99});
  m.vertices[5] = {std::numeric_limits<double>::infinity(), 0, 0};
  m.triangles.push_back({2, 2, 3});
  const std::vector<std::string> expected{
      "triangle 12 has vertex index 99 out of range (8 vertices)",
      "vertex 5 has a non-finite coordinate (inf, 0, 0)",
      "triangle 13 has zero area (vertices 2, 2, 3)"};
  EXPECT_EQ(mesh_problems(m), expected);
}

TEST(MeshProblems, DegenerateListIsBounded) {
  TriMesh m = box({0, 0, 0}, {1, 1, 1});
  for (uint32_t i = 0; i < 7; ++i) m.triangles.push_back({i, i, (i + 1) % 8});  // 12..18
  const auto p = mesh_problems(m, 3);
  const std::vector<std::string> expected{"triangle 12 has zero area (vertices 0, 0, 1)",
                                          "triangle 13 has zero area (vertices 1, 1, 2)",
                                          "triangle 14 has zero area (vertices 2, 2, 3)",
                                          "... and 4 more zero-area triangles"};
  EXPECT_EQ(p, expected);
  EXPECT_EQ(mesh_problems(m, 0), std::vector<std::string>{"7 zero-area triangles"});
  EXPECT_EQ(mesh_problems(m).size(), 6u);  // default 5 listed + the rest line
  EXPECT_EQ(mesh_problems(m).back(), "... and 2 more zero-area triangles");
}

TEST(MeshProblems, ZeroAreaIsRelativeToSize) {
  // A sliver whose height is 1e-9 of its length is thin but real; 1e-14 is zero.
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1e-3, 0, 0}, {0.5e-3, 1e-12, 0}, {0.5e-3, 1e-17, 0}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}};
  EXPECT_FALSE(zero_area(m, 0));
  EXPECT_TRUE(zero_area(m, 1));
  EXPECT_EQ(mesh_problems(m),
            std::vector<std::string>{"triangle 1 has zero area (vertices 0, 1, 3)"});
}

TEST(MaxDistance, FarthestVertex) {
  const TriMesh m = box({-1, -2, -2}, {1, 2, 2});
  EXPECT_NEAR(max_distance(m, {0, 0, 0}), 3.0, 1e-15);
  EXPECT_NEAR(max_distance(m, {1, 2, 2}), std::sqrt(4.0 + 16 + 16), 1e-15);
  EXPECT_EQ(max_distance(TriMesh{}, {0, 0, 0}), 0.0);
}

}  // namespace
}  // namespace tactus::geometry
