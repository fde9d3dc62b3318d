#include "tests/fuzz/fuzz_model.h"

#include <filesystem>
#include <utility>

#include "components/kernel/error.h"

namespace tactus::fuzz {

std::vector<geometry::TriMesh> model_meshes(const std::string& path, double scale) {
  const std::string stem = std::filesystem::path(path).stem().string();
  if (stem != "cube" && stem != "inverted")
    throw SpecError(SourceLoc{path}, "no such model (the fuzz targets know cube.* and inverted.*)");
  geometry::TriMesh m;
  m.name = path;
  for (int i = 0; i < 8; ++i)  // vertex i at (bit 0, bit 1, bit 2) of i
    m.vertices.push_back({scale * (i & 1), scale * ((i >> 1) & 1), scale * ((i >> 2) & 1)});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  if (stem == "inverted")
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return {m};
}

}  // namespace tactus::fuzz
