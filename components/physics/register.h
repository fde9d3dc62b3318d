#pragma once

#include "components/kernel/registry.h"
#include "components/physics/scene.h"

namespace tactus::physics {

// Registers physics.ode and the physics value types; scenes read meshes and build hands
// through `loaders`.
void register_physics(Registry& reg, const SceneLoaders& loaders);

}  // namespace tactus::physics
