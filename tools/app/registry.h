// The application's registry: every implementation and value type of this build, assembled above
// every layer (components, models, hw, viz), so that no module depends on another to be listed.
// The command line, the tests, the benchmarks and examples/embed.cpp all start from it.
#pragma once

#include "components/kernel/registry.h"
#include "components/physics/scene.h"

namespace tactus::app {

// A fresh registry with every module's register_<module>() applied. By value: a caller that adds
// its own implementations (test probes) adds them to its copy; one that needs it often keeps
// one (`static const Registry reg = make_registry();`). Building it takes microseconds.
Registry make_registry();

// How this build's scenes read meshes (models/scene/import.h) and build hands
// (hand/scene_proxies.h); make_registry() hands them to physics, grasp and viz.
physics::SceneLoaders scene_loaders();

}  // namespace tactus::app
