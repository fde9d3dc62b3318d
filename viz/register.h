// Registers the renderers (viz.frames); scenes read meshes and build hands through `loaders`.
// tools/app/registry.h calls it with the rest: components do not depend on viz.
#pragma once

#include "components/kernel/registry.h"
#include "components/physics/scene.h"

namespace tactus::viz {

void register_viz(Registry& reg, const physics::SceneLoaders& loaders);

}  // namespace tactus::viz
