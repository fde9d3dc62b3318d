#include "viz/register.h"

#include "viz/frames.h"

namespace tactus::viz {

void register_viz(Registry& reg, physics::SceneLoaders loaders) {
  reg.add_impl({"viz.frames",
                "the physics scene drawn as PNG frames or a video, headless (observer; tactus view "
                "shows it)",
                [loaders](Config& cfg) -> std::unique_ptr<Component> {
                  return std::make_unique<Frames>(cfg, loaders);
                },
                "", ""});
}

}  // namespace tactus::viz
