// The VRML and X3D files that crashed, hung or flooded Coin3D and assimp are refused before
// either reader sees them, each with the file, the line and what is wrong
// (tests/data/models/, docs/import.md "Guards").
#include <fstream>

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "models/scene/import.h"
#include "tests/support/run_helpers.h"

namespace tactus::models {
namespace {

struct Guarded {
  const char* file;     // in tests/data/models
  const char* message;  // after "<path>:"
};

void PrintTo(const Guarded& c, std::ostream* os) {
  *os << c.file;
}

const Guarded kCases[] = {
    {"use_cycle.wrl", "3:56: USE A inside the DEF A it names: the node would contain itself"},
    {"proto_recursive.wrl", "3:35: PROTO P instantiates itself: its expansion never ends"},
    {"inline_self.wrl",
     "3:14: Inline \"inline_self.wrl\" is this file or one that includes it: the inclusion "
     "never ends"},
    {"inline_dev_zero.wrl",
     "3:14: Inline \"/dev/zero\": /dev/zero: cannot open Inline target: it is a character "
     "device, not a regular file"},
    {"use_bomb.wrl",
     "25:46: written out (every USE, PROTO instance and Inline expanded), the model is larger "
     "than 256 MiB (a USE bomb?)"},
    {"deep.wrl", "131:7: the model nests deeper than 256 levels"},
    {"use_cycle.x3d", "5:41: USE A inside the DEF A it names: the node would contain itself"},
    {"group_use.x3d",
     "7:1: <Group USE='a0'>: after the <Group USE=...> before it, assimp 5.2's X3D reader has "
     "left its scene tree and would abort here; write those instances as <Transform USE=...>"},
    {"deep.x3d", "5:1779: the model nests deeper than 256 levels"},
};

std::string import_error(const std::string& path) {
  try {
    import_model(path);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "(no SpecError)";
}

class ImportGuard : public ::testing::TestWithParam<Guarded> {};

TEST_P(ImportGuard, RefusesTheFileWithItsPlace) {
  const std::string path = test::source_path("tests/data/models/") + GetParam().file;
  EXPECT_EQ(import_error(path), path + ":" + GetParam().message);
}

std::string case_name(const ::testing::TestParamInfo<Guarded>& info) {
  std::string n = info.param.file;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(, ImportGuard, ::testing::ValuesIn(kCases), case_name);

TEST(ImportGuardFiles, ACompressedVrmlFileIsRefused) {
  const std::string path = test::temp_path("packed.wrl");
  std::ofstream(path, std::ios::binary) << "\x1f\x8b\x08\x00rest";
  EXPECT_EQ(import_error(path),
            path +
                ": a compressed VRML file is not read (its expanded size cannot be checked "
                "before Coin3D expands it); decompress it first");
}

TEST(ImportGuardFiles, ModelsThatInstanceWithinTheRulesStillImport) {
  // ComputerKeyboard.x3d has <Group USE> inside Transforms and 57 <Transform USE>.
  EXPECT_GT(import_model("/usr/share/assimp/models/X3D/ComputerKeyboard.x3d").meshes.size(), 1u);
  const std::string path = test::temp_path("instances.wrl");
  std::ofstream(path) << "#VRML V2.0 utf8\nDEF B Shape { geometry Box {} }\n"
                         "Transform { translation 2 0 0 children [ USE B ] }\n";
  EXPECT_EQ(merged_mesh(import_model(path)).triangles.size(), 24u);
}

}  // namespace
}  // namespace tactus::models
