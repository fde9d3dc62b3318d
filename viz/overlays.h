// What the frames show on top of the scene: contact points and normals, the vibration of each
// actuator, and the simulated time. Each is drawn after SceneDrawer::draw and is switched by a
// parameter of the renderer (frames.h).
#pragma once

#include <string_view>

#include "components/devices/types.h"
#include "components/kernel/time.h"
#include "components/physics/types.h"
#include "viz/draw.h"
#include "viz/gl_api.h"

namespace tactus::viz {

// Contact points as 4-pixel red dots and their normals (from body2 into body1) as yellow lines
// `normal_length_m` long, in front of everything, with the camera's matrices loaded.
void draw_contacts(const GlApi& gl, const physics::ContactList& contacts, bool points, bool normals,
                   double normal_length_m);

// One bar per actuator in the bottom-left corner, in kActuatorNames order (thumb .. palm):
// a dark slot 100 pixels high per bar, filled from the bottom by the amplitude (0..1, clamped).
void draw_vibration_bars(const GlApi& gl, const devices::Amplitudes& amplitude, int width_px,
                         int height_px);

// `text` in a built-in 3 × 5 pixel font (digits, ". s - =" and "D E H L P S"; other characters
// leave a gap), each font pixel `scale` pixels wide, its top-left corner at (x_px, y_px) from
// the image's top-left corner.
void draw_text(const GlApi& gl, std::string_view text, float x_px, float y_px, float scale,
               const Colour& colour, int width_px, int height_px);

// The simulated time as "12.345 s" in the top-left corner, the font scaled 4 times.
void draw_time_text(const GlApi& gl, Time t, int width_px, int height_px);

}  // namespace tactus::viz
