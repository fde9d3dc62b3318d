// glTF/GLB, OBJ, PLY, STL and X3D through assimp: nodes with their names and transforms,
// triangulated meshes in their node's frame, materials' diffuse colour.
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "components/kernel/error.h"
#include "models/scene/import_detail.h"

namespace tactus::models::detail {
namespace {

SceneNode convert_node(const aiNode& n, unsigned num_meshes) {
  SceneNode out;
  out.name = n.mName.C_Str();
  const aiMatrix4x4& m = n.mTransformation;  // row-major, translation in a4 b4 c4
  out.to_parent = {m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4,
                   m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4};
  for (unsigned i = 0; i < n.mNumMeshes; ++i)
    if (n.mMeshes[i] < num_meshes) out.meshes.push_back(static_cast<int>(n.mMeshes[i]));
  for (unsigned i = 0; i < n.mNumChildren; ++i)
    if (n.mChildren[i]) out.children.push_back(convert_node(*n.mChildren[i], num_meshes));
  return out;
}

geometry::TriMesh convert_mesh(const aiMesh& m, unsigned index) {
  geometry::TriMesh out;
  out.name = m.mName.length > 0 ? m.mName.C_Str() : "mesh " + std::to_string(index);
  out.vertices.reserve(m.mNumVertices);
  for (unsigned i = 0; i < m.mNumVertices; ++i)
    out.vertices.push_back({m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z});
  // After aiProcess_Triangulate a face has 3 indices, or 1-2 for points and lines (skipped).
  for (unsigned i = 0; i < m.mNumFaces; ++i) {
    const aiFace& f = m.mFaces[i];
    if (f.mNumIndices == 3 && f.mIndices)
      out.triangles.push_back({f.mIndices[0], f.mIndices[1], f.mIndices[2]});
  }
  return out;
}

Material convert_material(const aiMaterial& m) {
  Material out;
  aiString name;
  if (m.Get(AI_MATKEY_NAME, name) == aiReturn_SUCCESS) out.name = name.C_Str();
  aiColor4D c;
  if (m.Get(AI_MATKEY_COLOR_DIFFUSE, c) == aiReturn_SUCCESS ||
      m.Get(AI_MATKEY_BASE_COLOR, c) == aiReturn_SUCCESS)
    out.diffuse_rgba = {c.r, c.g, c.b, c.a};
  float opacity = 1;
  if (m.Get(AI_MATKEY_OPACITY, opacity) == aiReturn_SUCCESS) out.diffuse_rgba[3] = opacity;
  return out;
}

// assimp 5.2's PLY reader loops forever on a header without "end_header": look for it first
// (in the first 1 MiB, more than any real header needs).
void check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 20, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.rfind("ply", 0) == 0 && head.find("\nend_header") == std::string::npos)
    throw SpecError(SourceLoc{path}, "cannot parse model: PLY header without end_header");
}

}  // namespace

ImportedModel read_with_assimp(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ply") check_ply_header(path);
  Assimp::Importer importer;
  const auto parse_error = [&] {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown error";
    return SpecError(SourceLoc{path}, "cannot parse model: " + why);
  };
  // Triangulate polygons; keep the node hierarchy (no PreTransformVertices).
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!scene) throw parse_error();
  // Non-finite coordinates must be found before vertices are joined: joining compares
  // positions, and a NaN compares in ways that merge it into a finite neighbour.
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    if (!scene->mMeshes[i]) continue;
    const geometry::TriMesh raw = convert_mesh(*scene->mMeshes[i], i);
    std::vector<std::string> bad;
    for (const auto& p : geometry::mesh_problems(raw))
      if (p.find("non-finite") != std::string::npos) bad.push_back(p);
    if (!bad.empty()) {
      std::string s = "mesh \"" + raw.name + "\": ";
      for (size_t k = 0; k < bad.size(); ++k) s += (k ? "; " : "") + bad[k];
      throw SpecError(SourceLoc{path}, s);
    }
  }
  // Then share identical vertices.
  scene = importer.ApplyPostProcessing(aiProcess_JoinIdenticalVertices);
  if (!scene) throw parse_error();
  ImportedModel model;
  model.file = path;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i)
    model.meshes.push_back(scene->mMeshes[i] ? convert_mesh(*scene->mMeshes[i], i)
                                             : geometry::TriMesh{});
  for (unsigned i = 0; i < scene->mNumMaterials; ++i)
    model.materials.push_back(scene->mMaterials[i] ? convert_material(*scene->mMaterials[i])
                                                   : Material{});
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const unsigned mat = scene->mMeshes[i] ? scene->mMeshes[i]->mMaterialIndex : ~0u;
    // assimp invents a material for formats without them: "DefaultMaterial" (STL, OBJ without
    // MTL) or an unnamed white one (PLY). Neither is a material of the file.
    const bool real = mat < scene->mNumMaterials && scene->mMaterials[mat] &&
                      !model.materials[mat].name.empty() &&
                      model.materials[mat].name != AI_DEFAULT_MATERIAL_NAME;
    model.mesh_material.push_back(real ? static_cast<int>(mat) : -1);
  }
  if (scene->mRootNode) model.root = convert_node(*scene->mRootNode, scene->mNumMeshes);
  return model;
}

}  // namespace tactus::models::detail
