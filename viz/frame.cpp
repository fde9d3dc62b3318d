#include "viz/frame.h"

#include <cstdio>

#include "viz/overlays.h"

namespace tactus::viz {

void render_frame(const GlApi& gl, const SceneDrawer& drawer, const Camera& camera, int width_px,
                  int height_px, const FrameSnapshot& frame, const Overlays& overlays,
                  std::vector<HandSkin>& skins) {
  std::vector<char> marks(frame.states.size(), SceneDrawer::kPlain);
  if (overlays.grasps)
    for (const ObjectMark& o : frame.objects)
      if (o.held && static_cast<size_t>(o.body) < marks.size())
        marks[static_cast<size_t>(o.body)] = SceneDrawer::kHighlighted;
  const auto& hands = drawer.hands();
  std::vector<size_t> skinned;
  for (size_t h = 0; h < skins.size() && h < frame.hand_links.size(); ++h) {
    if (frame.hand_links[h].size() != static_cast<size_t>(hand::kLinkCount)) continue;
    skinned.push_back(h);
    for (int j = 0; j < hands[h].body_count; ++j)
      marks[static_cast<size_t>(hands[h].first_body + j)] = SceneDrawer::kHidden;
  }
  drawer.draw(gl, camera, width_px, height_px, frame.states, marks);
  const Colour& skin = drawer.style().hand;
  gl.Color3ub(skin.r, skin.g, skin.b);
  for (size_t h : skinned) draw_mesh(gl, skins[h].pose(frame.hand_links[h]));
  for (size_t h = 0; h < hands.size(); ++h) {
    const bool links = h < skins.size() && h < frame.ghost_links.size() &&
                       frame.ghost_links[h].size() == static_cast<size_t>(hand::kLinkCount);
    const bool proxies = h < frame.ghost_proxies.size() &&
                         frame.ghost_proxies[h].size() == static_cast<size_t>(hands[h].body_count);
    if (links)
      drawer.draw_ghost(gl, h, {}, &skins[h].pose(frame.ghost_links[h]), overlays.ghost_alpha);
    else if (proxies)
      drawer.draw_ghost(gl, h, frame.ghost_proxies[h], nullptr, overlays.ghost_alpha);
  }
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
