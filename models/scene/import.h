// Model import: glTF/GLB, OBJ, PLY, STL and X3D through assimp, VRML97 (.wrl) through Coin3D.
// Both give the same structure: a node tree with names and transforms, and meshes. How VRML
// nodes map to SceneNode, the units, and the degenerate-triangle policy: docs/import.md.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "components/geometry/trimesh.h"

namespace tactus::models {

struct Material {
  std::string name;
  std::array<double, 4> diffuse_rgba{0.8, 0.8, 0.8, 1.0};
};

struct SceneNode {
  std::string name;
  // Transform from this node's frame to its parent's: row-major 4x4, metres.
  std::array<double, 16> to_parent{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::vector<int> meshes;  // indices into ImportedModel::meshes
  std::vector<SceneNode> children;
};

struct ImportedModel {
  std::string file;
  SceneNode root;
  std::vector<geometry::TriMesh> meshes;  // in the frame of the node that holds them
  std::vector<int> mesh_material;         // per mesh: index into materials, or -1
  std::vector<Material> materials;
  // Zero-area triangles removed on import (docs/import.md: "Degenerate triangles").
  size_t dropped_triangles = 0;
};

// Reads a model file, chosen by extension (case-insensitive): .gltf .glb .obj .ply .stl .x3d
// (assimp), .wrl (Coin3D). `scale` multiplies every coordinate (files in mm: 0.001).
// Throws tactus::SpecError whose message names the file and the problem: missing file,
// unknown format, a parse error, no triangles, NaN or infinite coordinates, degenerate
// triangles.
//
// Every mesh that import_model returns has at least one triangle, finite coordinates, indices in
// range, no zero-area triangle (they are dropped and counted in dropped_triangles; a mesh made
// only of them is an error) and no vertex that no triangle uses. Meshes holding only points or
// lines are left out. `scale` also multiplies the translations of the node transforms, so the
// whole model scales about the root's origin.
ImportedModel import_model(const std::string& path, double scale = 1.0);

// The extensions import_model accepts, lower case with the dot, in the order messages list them.
const std::vector<std::string>& supported_extensions();

// One mesh per node that holds meshes, transformed into the root frame and named by the node
// path from the root ("root/arm/hand"), in depth-first file order.
std::vector<geometry::TriMesh> node_meshes(const ImportedModel& model);

// Every mesh of the model transformed into the root frame and merged into one (a mesh that
// several nodes use appears once per node; under a mirroring transform the winding is swapped
// back to outward). Its name is the model's file.
geometry::TriMesh merged_mesh(const ImportedModel& model);

}  // namespace tactus::models
