#pragma once

#include "components/kernel/registry.h"
#include "components/physics/scene.h"

namespace tactus::grasp {

// Registers grasp.classifier, grasp.coupling and the grasp value types; both read the physics
// scene through `loaders`.
void register_grasp(Registry& reg, const physics::SceneLoaders& loaders);

}  // namespace tactus::grasp
