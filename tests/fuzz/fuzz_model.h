// The model files the fuzz targets know, in place of the importers (models/scene/import.h,
// assimp and Coin, which the fuzz build does not link): by file name, "cube.*" is a closed cube
// of edge `scale` m with outward winding and "inverted.*" the same cube wound inward; any other
// name is a SpecError, as a missing file is.
#pragma once

#include <string>
#include <vector>

#include "components/geometry/trimesh.h"

namespace tactus::fuzz {

std::vector<geometry::TriMesh> model_meshes(const std::string& path, double scale);

}  // namespace tactus::fuzz
