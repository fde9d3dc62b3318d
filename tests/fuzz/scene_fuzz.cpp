// libFuzzer target for the scene loader: the input is a scene file's bytes (docs/scenes.md),
// parsed (physics/scene.h) and, if it parses, built into an ODE world (physics/ode_world.h)
// that takes a few steps, as the contact solver does at elaboration and in its first instants.
//
// Model files are not read: the mesh loader is tests/fuzz/fuzz_model.h (a cube, wound outward
// or inward, by file name; any other name a SpecError). The hand builder gives each hand one
// kinematic palm box at its wrist pose (the hand model itself needs Simbody).
//
// A SpecError (bad input, exit 2) is the documented outcome of a bad scene; anything else is a
// finding: a crash, an abort (ODE's own checks abort), a sanitizer report, any other exception,
// a leak, or a hang (-timeout).
//
// Build: tests/fuzz/CMakeLists.txt. Seeds: tests/fuzz/corpus/scene/.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/physics/ode_world.h"
#include "components/physics/scene.h"
#include "tests/fuzz/fuzz_model.h"

namespace ph = tactus::physics;

namespace {

std::vector<ph::Body> palm(const ph::HandSpec& hand) {
  ph::Body b;
  b.name = hand.name + "_palm";
  b.shape.kind = ph::Shape::kBox;
  b.shape.size_m = {0.09, hand.breadth_m, 0.03};
  b.kinematic = true;
  b.pose = hand.wrist;
  b.material = hand.material;
  b.region = 5;  // palm
  return {b};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ph::Scene scene;
  try {
    scene = ph::parse_scene(text, "fuzz.yaml", ph::SceneLoaders{tactus::fuzz::model_meshes, palm, {}});
  } catch (const tactus::SpecError&) {
    return 0;
  }
  ph::OdeWorld world(scene, ph::WorldParams{});
  for (int i = 0; i < 3; ++i) world.step(0.005, 1);
  return 0;
}
