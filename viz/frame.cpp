#include "viz/frame.h"

#include <cstdio>

#include "viz/overlays.h"

namespace tactus::viz {

void render_frame(const GlApi& gl, const SceneDrawer& drawer, const Camera& camera, int width_px,
                  int height_px, const FrameSnapshot& frame, const Overlays& overlays) {
  std::vector<char> held(frame.states.size(), 0);
  if (overlays.grasps)
    for (const ObjectMark& o : frame.objects)
      if (o.held && static_cast<size_t>(o.body) < held.size())
        held[static_cast<size_t>(o.body)] = 1;
  drawer.draw(gl, camera, width_px, height_px, frame.states, held);
  if (overlays.contacts || overlays.normals)
    draw_contacts(gl, frame.contacts, overlays.contacts, overlays.normals,
                  overlays.normal_length_m);
  if (overlays.grasps)
    for (const ObjectMark& o : frame.objects) {
      if (!o.held) continue;
      const auto px =
          project(camera, width_px, height_px, frame.states[static_cast<size_t>(o.body)].p_m);
      if (!px) continue;
      char text[48];
      std::snprintf(text, sizeof text, "HELD EPS=%.4f", o.epsilon);
      draw_text(gl, text, static_cast<float>((*px)[0]) + 16, static_cast<float>((*px)[1]) - 8, 3,
                highlight({255, 255, 255}), width_px, height_px);
    }
  if (overlays.vibration) draw_vibration_bars(gl, frame.amplitude, width_px, height_px);
  if (overlays.time) draw_time_text(gl, frame.t, width_px, height_px);
}

}  // namespace tactus::viz
