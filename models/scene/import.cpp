// Model import: choosing the reader, the checks every model passes, scale, merging.
// The readers are in import_assimp.cpp and import_coin.cpp; docs/import.md describes the rules.
#include "models/scene/import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "components/kernel/error.h"
#include "components/kernel/input_file.h"
#include "models/scene/import_detail.h"
#include "models/scene/import_guard.h"

namespace tactus::models {
namespace detail {

Mat4 identity() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[i * 4 + k] * b[k * 4 + j];
      r[i * 4 + j] = s;
    }
  return r;
}

geometry::Vec3 transform_point(const Mat4& m, const geometry::Vec3& p) {
  geometry::Vec3 r{};
  for (int i = 0; i < 3; ++i)
    r[i] = m[i * 4 + 0] * p[0] + m[i * 4 + 1] * p[1] + m[i * 4 + 2] * p[2] + m[i * 4 + 3];
  return r;
}

Mat4 affine_inverse(const Mat4& m) {
  // Inverse of the 3x3 part by cofactors, then t' = -A⁻¹ t.
  const auto a = [&](int i, int j) { return m[i * 4 + j]; };
  const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  const double c01 = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
  const double c02 = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  const double det = a(0, 0) * c00 + a(0, 1) * c01 + a(0, 2) * c02;
  if (!(std::abs(det) > 0) || !std::isfinite(det)) throw std::domain_error("singular transform");
  const double inv[9] = {c00 / det,
                         (a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2)) / det,
                         (a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1)) / det,
                         c01 / det,
                         (a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)) / det,
                         (a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2)) / det,
                         c02 / det,
                         (a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1)) / det,
                         (a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0)) / det};
  Mat4 r = identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = inv[i * 3 + j];
    r[i * 4 + 3] =
        -(inv[i * 3 + 0] * a(0, 3) + inv[i * 3 + 1] * a(1, 3) + inv[i * 3 + 2] * a(2, 3));
  }
  return r;
}

}  // namespace detail

namespace {

using detail::Mat4;

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

double det3(const Mat4& m) {
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
         m[2] * (m[4] * m[9] - m[5] * m[8]);
}

void scale_nodes(SceneNode& n, double scale) {
  for (int i = 0; i < 3; ++i) n.to_parent[i * 4 + 3] *= scale;
  for (auto& c : n.children) scale_nodes(c, scale);
}

void check_nodes(const SceneNode& n, const SourceLoc& where) {
  for (double x : n.to_parent)
    if (!std::isfinite(x))
      throw SpecError(where, "node \"" + n.name + "\": the transform has a non-finite entry");
  for (const auto& c : n.children) check_nodes(c, where);
}

// Renumbers node mesh references after meshes were removed (-1: removed).
void remap_nodes(SceneNode& n, const std::vector<int>& new_index) {
  std::vector<int> kept;
  for (int m : n.meshes)
    if (m >= 0 && m < static_cast<int>(new_index.size()) && new_index[m] >= 0)
      kept.push_back(new_index[m]);
  n.meshes = std::move(kept);
  for (auto& c : n.children) remap_nodes(c, new_index);
}

// Removes vertices that no triangle uses, keeping the order of the others.
void compact(geometry::TriMesh& m) {
  std::vector<int64_t> map(m.vertices.size(), -1);
  std::vector<geometry::Vec3> kept;
  for (auto& t : m.triangles)
    for (auto& k : t) {
      if (map[k] < 0) map[k] = 0;  // mark
    }
  for (size_t i = 0; i < m.vertices.size(); ++i)
    if (map[i] >= 0) {
      map[i] = static_cast<int64_t>(kept.size());
      kept.push_back(m.vertices[i]);
    }
  for (auto& t : m.triangles)
    for (auto& k : t) k = static_cast<uint32_t>(map[k]);
  m.vertices = std::move(kept);
}

// The checks and the degenerate-triangle policy (docs/import.md), after scaling.
void finish(ImportedModel& model, double scale, const SourceLoc& where) {
  for (auto& mesh : model.meshes)
    for (auto& v : mesh.vertices)
      for (double& x : v) x *= scale;
  scale_nodes(model.root, scale);
  check_nodes(model.root, where);

  std::vector<int> new_index(model.meshes.size(), -1);
  std::vector<geometry::TriMesh> kept;
  std::vector<int> kept_material;
  for (size_t i = 0; i < model.meshes.size(); ++i) {
    auto& mesh = model.meshes[i];
    if (mesh.triangles.empty()) continue;  // points or lines only: nothing to touch or see
    // Out-of-range indices and non-finite coordinates are errors.
    std::vector<std::string> fatal;
    for (const auto& p : geometry::mesh_problems(mesh))
      if (p.find("zero area") == std::string::npos && p.find("zero-area") == std::string::npos)
        fatal.push_back(p);
    if (!fatal.empty()) throw SpecError(where, "mesh \"" + mesh.name + "\": " + join(fatal, "; "));
    // Zero-area triangles are dropped; a mesh made only of them is an error.
    std::vector<std::array<uint32_t, 3>> good;
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      if (!geometry::zero_area(mesh, t)) good.push_back(mesh.triangles[t]);
    if (good.empty()) {
      std::vector<std::string> listed;
      for (const auto& p : geometry::mesh_problems(mesh))
        if (p != "no triangles") listed.push_back(p);
      throw SpecError(where, "mesh \"" + mesh.name + "\": all " +
                                 std::to_string(mesh.triangles.size()) +
                                 " triangles have zero area: " + join(listed, "; "));
    }
    model.dropped_triangles += mesh.triangles.size() - good.size();
    mesh.triangles = std::move(good);
    compact(mesh);
    new_index[i] = static_cast<int>(kept.size());
    kept.push_back(std::move(mesh));
    kept_material.push_back(i < model.mesh_material.size() ? model.mesh_material[i] : -1);
  }
  if (kept.empty()) throw SpecError(where, "no triangles in the model");
  model.meshes = std::move(kept);
  model.mesh_material = std::move(kept_material);
  remap_nodes(model.root, new_index);
}

// Appends one mesh per node that holds meshes, in the root frame, named by its node path.
void collect(const ImportedModel& model, const SceneNode& node, const Mat4& parent,
             const std::string& path, std::vector<geometry::TriMesh>& out) {
  const Mat4 world = detail::mul(parent, node.to_parent);
  const bool mirrored = det3(world) < 0;
  const std::string here = path.empty() ? node.name : path + "/" + node.name;
  geometry::TriMesh part;
  part.name = here;
  for (int mi : node.meshes) {
    if (mi < 0 || mi >= static_cast<int>(model.meshes.size())) continue;
    const auto& mesh = model.meshes[mi];
    const auto base = static_cast<uint32_t>(part.vertices.size());
    const int material = mi < static_cast<int>(model.mesh_material.size())
                             ? model.mesh_material[static_cast<size_t>(mi)]
                             : -1;
    const std::array<double, 4> rgba =
        material >= 0 ? model.materials[static_cast<size_t>(material)].diffuse_rgba
                      : Material{}.diffuse_rgba;
    if (std::any_of(model.mesh_material.begin(), model.mesh_material.end(),
                    [](int m) { return m >= 0; }))
      part.triangle_rgb.insert(
          part.triangle_rgb.end(), mesh.triangles.size(),
          {static_cast<float>(rgba[0]), static_cast<float>(rgba[1]), static_cast<float>(rgba[2])});
    for (const auto& v : mesh.vertices) part.vertices.push_back(detail::transform_point(world, v));
    for (const auto& t : mesh.triangles) {
      // A mirroring transform turns outward winding inward: swap two corners back.
      if (mirrored)
        part.triangles.push_back({base + t[0], base + t[2], base + t[1]});
      else
        part.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
  }
  if (!part.triangles.empty()) out.push_back(std::move(part));
  for (const auto& c : node.children) collect(model, c, world, here, out);
}

}  // namespace

const std::vector<std::string>& supported_extensions() {
  static const std::vector<std::string> ext{".gltf", ".glb", ".obj", ".ply",
                                            ".stl",  ".x3d", ".wrl"};
  return ext;
}

ImportedModel import_model(const std::string& path, double scale) {
  const SourceLoc where{path};
  if (!std::isfinite(scale) || scale <= 0) {
    std::ostringstream s;
    s << "scale must be positive and finite, got " << scale;
    throw SpecError(where, s.str());
  }
  check_input_file(path, "model", kMaxModelBytes);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto& known = supported_extensions();
  if (std::find(known.begin(), known.end(), ext) == known.end())
    throw SpecError(where, "unknown model format " +
                               (ext.empty() ? std::string("(no extension)") : "\"" + ext + "\"") +
                               "; supported: " + join(known, " "));

  detail::guard_model(path);
  ImportedModel model;
  try {
    model = ext == ".wrl" ? detail::read_with_coin(path) : detail::read_with_assimp(path);
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& e) {
    throw SpecError(where, std::string("cannot read model: ") + e.what());
  }
  model.file = path;
  finish(model, scale, where);
  return model;
}

std::vector<geometry::TriMesh> node_meshes(const ImportedModel& model) {
  std::vector<geometry::TriMesh> out;
  collect(model, model.root, detail::identity(), "", out);
  return out;
}

geometry::TriMesh merged_mesh(const ImportedModel& model) {
  geometry::TriMesh out = geometry::concatenate(node_meshes(model));
  out.name = model.file;
  return out;
}

}  // namespace tactus::models
