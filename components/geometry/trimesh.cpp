// Mass properties of closed triangle meshes and the checks that make a mesh usable.
//
// Method (see docs/import.md): every triangle (a, b, c) and a reference point r0 span a signed
// tetrahedron. Its signed volume is det(a', b', c') / 6 with a' = a - r0 etc., positive when the
// triangle is counter-clockwise seen from outside. Integrating 1, x and x xᵀ over each
// tetrahedron and summing gives the volume, the first moment and the second-moment matrix of
// the solid (divergence theorem: the contributions outside the solid cancel). For the tetrahedron
// (0, a, b, c) with D = det(a, b, c):
//   ∫ dV        = D / 6
//   ∫ x dV      = D / 24 · (a + b + c)
//   ∫ x xᵀ dV   = D / 120 · (s sᵀ + a aᵀ + b bᵀ + c cᵀ),  s = a + b + c
// (from ∫u² = 1/60 and ∫uv = 1/120 over the unit simplex). The inertia about the centre of mass
// follows from the second moments by the parallel-axis shift: C = ∫ρ x xᵀ − m g gᵀ,
// I = tr(C)·1 − C. r0 is the mean of the vertices, which keeps the products small for meshes far
// from their origin.
#include "components/geometry/trimesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tactus::geometry {
namespace {

Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

std::string vec(const Vec3& v) {
  return "(" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + ")";
}

bool index_ok(const TriMesh& m, const std::array<uint32_t, 3>& t) {
  return t[0] < m.vertices.size() && t[1] < m.vertices.size() && t[2] < m.vertices.size();
}

std::string index_problem(const TriMesh& m, size_t i) {
  const auto& t = m.triangles[i];
  const size_t n = m.vertices.size();
  const uint32_t bad = t[0] >= n ? t[0] : t[1] >= n ? t[1] : t[2];
  return "triangle " + std::to_string(i) + " has vertex index " + std::to_string(bad) +
         " out of range (" + std::to_string(n) + " vertices)";
}

std::string vertex_problem(const TriMesh& m, size_t i) {
  return "vertex " + std::to_string(i) + " has a non-finite coordinate " + vec(m.vertices[i]);
}

// Zero area at double precision: twice the area is at most 1e-12 times the squared longest
// edge (the triangle's height is below 1e-12 of its length), or all three points coincide.
bool degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = sub(b, a), bc = sub(c, b), ca = sub(a, c);
  const double l2 = std::max({dot(ab, ab), dot(bc, bc), dot(ca, ca)});
  if (l2 == 0) return true;
  const Vec3 n = cross(ab, sub(c, a));
  return std::sqrt(dot(n, n)) <= 1e-12 * l2;
}

// Appends at most max_listed of `items`, then one "... and N more <what>" line.
void add_listed(std::vector<std::string>& out, const std::vector<std::string>& items,
                size_t max_listed, const std::string& what) {
  const size_t n = std::min(items.size(), max_listed);
  out.insert(out.end(), items.begin(), items.begin() + static_cast<std::ptrdiff_t>(n));
  if (items.size() > n) {
    const size_t rest = items.size() - n;
    out.push_back(
        (n > 0 ? "... and " + std::to_string(rest) + " more " : std::to_string(rest) + " ") + what);
  }
}

}  // namespace

std::vector<std::string> mesh_problems(const TriMesh& mesh, size_t max_listed) {
  std::vector<std::string> out;
  if (mesh.triangles.empty()) out.push_back("no triangles");

  std::vector<std::string> bad_vertex, bad_index, zero_area;
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!finite(mesh.vertices[i])) bad_vertex.push_back(vertex_problem(mesh, i));
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    if (!index_ok(mesh, t)) {
      bad_index.push_back(index_problem(mesh, i));
      continue;
    }
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    if (!finite(a) || !finite(b) || !finite(c)) continue;  // reported with the vertex
    if (degenerate(a, b, c))
      zero_area.push_back("triangle " + std::to_string(i) + " has zero area (vertices " +
                          std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                          std::to_string(t[2]) + ")");
  }
  add_listed(out, bad_index, max_listed, "triangles with an out-of-range index");
  add_listed(out, bad_vertex, max_listed, "vertices with a non-finite coordinate");
  add_listed(out, zero_area, max_listed, "zero-area triangles");
  return out;
}

MassProperties mass_properties(const TriMesh& mesh, double density_kg_m3, const std::string& what) {
  const auto fail = [&](const std::string& problem) {
    throw std::invalid_argument(what + ": " + problem);
  };
  if (!std::isfinite(density_kg_m3) || density_kg_m3 <= 0)
    fail("density must be positive and finite, got " + num(density_kg_m3) + " kg/m^3");
  if (mesh.triangles.empty()) fail("no triangles");
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    if (!index_ok(mesh, mesh.triangles[i])) fail(index_problem(mesh, i));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!finite(mesh.vertices[i])) fail(vertex_problem(mesh, i));

  // Reference point: mean of the vertices that triangles use.
  Vec3 r0{0, 0, 0};
  {
    std::vector<char> used(mesh.vertices.size(), 0);
    size_t n = 0;
    for (const auto& t : mesh.triangles)
      for (uint32_t k : t)
        if (!used[k]) {
          used[k] = 1;
          ++n;
          for (int j = 0; j < 3; ++j) r0[j] += mesh.vertices[k][j];
        }
    for (int j = 0; j < 3; ++j) r0[j] /= static_cast<double>(n);
  }

  double six_v = 0;            // Σ D
  Vec3 m1{0, 0, 0};            // Σ D (a + b + c)
  std::array<double, 9> m2{};  // Σ D (s sᵀ + a aᵀ + b bᵀ + c cᵀ)
  for (const auto& t : mesh.triangles) {
    const Vec3 a = sub(mesh.vertices[t[0]], r0), b = sub(mesh.vertices[t[1]], r0),
               c = sub(mesh.vertices[t[2]], r0);
    const double d = dot(a, cross(b, c));
    const Vec3 s{a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
    six_v += d;
    for (int i = 0; i < 3; ++i) m1[i] += d * s[i];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        m2[i * 3 + j] += d * (s[i] * s[j] + a[i] * a[j] + b[i] * b[j] + c[i] * c[j]);
  }
  const double volume = six_v / 6;
  if (!std::isfinite(volume)) fail("the volume is not finite (" + num(volume) + " m^3)");
  if (volume < 0)
    fail("the volume is negative (" + num(volume) +
         " m^3): the winding is inverted (triangles must be counter-clockwise seen from "
         "outside)");
  if (volume == 0) fail("the volume is zero: the mesh does not enclose a solid");

  MassProperties p;
  p.volume_m3 = volume;
  p.mass_kg = density_kg_m3 * volume;
  Vec3 g{};  // centre of mass relative to r0: (Σ D s / 24) / V
  for (int i = 0; i < 3; ++i) {
    g[i] = m1[i] / 24 / volume;
    p.com_m[i] = r0[i] + g[i];
  }
  // C = ρ ∫ x xᵀ about the centre of mass.
  std::array<double, 9> c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[i * 3 + j] = density_kg_m3 * m2[i * 3 + j] / 120 - p.mass_kg * g[i] * g[j];
  const double tr = c[0] + c[4] + c[8];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.inertia[i * 3 + j] = (i == j ? tr : 0.0) - c[i * 3 + j];
  // Symmetric bit for bit: every term above is computed symmetrically in i and j.
  return p;
}

bool zero_area(const TriMesh& mesh, size_t i) {
  const auto& t = mesh.triangles.at(i);
  return degenerate(mesh.vertices.at(t[0]), mesh.vertices.at(t[1]), mesh.vertices.at(t[2]));
}

double max_distance(const TriMesh& mesh, const Vec3& p) {
  double best = 0;
  for (const auto& v : mesh.vertices) {
    const Vec3 d = sub(v, p);
    best = std::max(best, std::sqrt(dot(d, d)));
  }
  return best;
}

TriMesh concatenate(const std::vector<TriMesh>& parts) {
  TriMesh out;
  if (!parts.empty()) out.name = parts.front().name;
  const bool coloured = std::any_of(parts.begin(), parts.end(),
                                    [](const TriMesh& p) { return !p.triangle_rgb.empty(); });
  for (const auto& p : parts) {
    const auto base = static_cast<uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const auto& t : p.triangles)
      out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    if (!coloured) continue;
    if (p.triangle_rgb.size() == p.triangles.size())
      out.triangle_rgb.insert(out.triangle_rgb.end(), p.triangle_rgb.begin(), p.triangle_rgb.end());
    else  // a part without colours: the importers' default grey
      out.triangle_rgb.insert(out.triangle_rgb.end(), p.triangles.size(), {0.8f, 0.8f, 0.8f});
  }
  return out;
}

}  // namespace tactus::geometry
