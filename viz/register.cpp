#include "viz/register.h"

#include "viz/frames.h"

namespace tactus::viz {

void register_viz(Registry& reg, const physics::SceneLoaders& loaders) {
  reg.add<Frames>("viz.frames", "viz/frames.h",
                  "the physics scene drawn as PNG frames or a video, headless (observer; tactus "
                  "view shows it)",
                  loaders);
}

}  // namespace tactus::viz
