// Every implementation and value type this build knows, in one registry.
#pragma once

#include "components/kernel/registry.h"
#include "components/physics/scene.h"

namespace tactus {

// Registers the kernel's own implementations (replay) and value types, then every module's.
void register_all(Registry& reg);

// How this build's scenes read meshes (models/scene/import.h) and build hands
// (hand/scene_proxies.h).
physics::SceneLoaders scene_loaders();

}  // namespace tactus
