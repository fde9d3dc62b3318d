// Internals of model import shared by the assimp and Coin3D readers (not a public interface).
#pragma once

#include <array>
#include <string>

#include "models/scene/import.h"

namespace tactus::models::detail {

using Mat4 = std::array<double, 16>;  // row-major, column vectors: p' = M p

Mat4 identity();
Mat4 mul(const Mat4& a, const Mat4& b);
geometry::Vec3 transform_point(const Mat4& m, const geometry::Vec3& p);
// Inverse of an affine matrix (last row 0 0 0 1); throws std::domain_error if singular.
Mat4 affine_inverse(const Mat4& m);

// The readers. They fill file, root, meshes, mesh_material and materials with what the file
// holds (no scale, no checks) and throw SpecError on a parse failure.
ImportedModel read_with_assimp(const std::string& path);
ImportedModel read_with_coin(const std::string& path);

}  // namespace tactus::models::detail
