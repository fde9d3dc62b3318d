// Registers the renderers (viz.frames); scenes read meshes and build hands through `loaders`.
// The command line's registry adds these to register_all's: components do not depend on viz.
#pragma once

#include "components/kernel/registry.h"
#include "components/physics/scene.h"

namespace tactus::viz {

void register_viz(Registry& reg, physics::SceneLoaders loaders);

}  // namespace tactus::viz
