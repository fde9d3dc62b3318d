#pragma once

#include "kernel/registry.h"
#include "physics/scene.h"

namespace tactus::physics {

// Registers physics.ode and the physics value types; meshes are read through `load_mesh`.
void register_components(Registry& reg, MeshLoader load_mesh);

}  // namespace tactus::physics
