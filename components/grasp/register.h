#pragma once

#include "kernel/registry.h"
#include "physics/scene.h"

namespace tactus::grasp {

// Registers grasp.classifier, grasp.coupling and the grasp value types; both read the physics
// scene through `loaders`.
void register_grasp(Registry& reg, physics::SceneLoaders loaders);

}  // namespace tactus::grasp
