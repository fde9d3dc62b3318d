// libFuzzer target for `tactus grasp`'s JSON input (docs/grasp.md): the input is the grasp file's
// bytes, given to the command (tools/tactus/grasp.cpp) on standard input, which reads it,
// validates it and analyses the grasp (components/grasp/analysis.h: force closure, epsilon and
// the qhull volume), as `tactus grasp -` does.
//
// The command itself turns a SpecError into its message and exit 2, so its exit code must be
// 0 or 2; anything else is a finding: another code, a crash, an abort, a sanitizer report, an
// exception out of the command, a leak, or a hang (-timeout). Object meshes are not imported:
// models::import_model is tests/fuzz/fuzz_model.h's cube here (assimp and Coin stay out).
// The command prints its result or its message: run with -close_fd_mask=3 to silence it.
//
// Build: tests/fuzz/CMakeLists.txt. Seeds: tests/fuzz/corpus/grasp/.
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "models/scene/import.h"
#include "tests/fuzz/fuzz_model.h"
#include "tools/tactus/commands.h"

namespace tactus::models {

ImportedModel import_model(const std::string& path, double scale) {
  ImportedModel m;
  m.file = path;
  m.meshes = fuzz::model_meshes(path, scale);
  m.root.meshes = {0};
  return m;
}

geometry::TriMesh merged_mesh(const ImportedModel& model) {
  return geometry::concatenate(model.meshes);
}

}  // namespace tactus::models

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::stringbuf in(std::string(reinterpret_cast<const char*>(data), size));
  std::streambuf* const previous = std::cin.rdbuf(&in);
  std::cin.clear();  // the previous input's end of file
  const int code = tactus::cli::grasp("-");
  std::cin.rdbuf(previous);
  if (code != tactus::cli::kOk && code != tactus::cli::kBadInput) std::abort();
  return 0;
}
