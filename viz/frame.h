// One frame: what it shows (a snapshot of committed port values) and how it is drawn. The
// headless writer (frame_writer.h) and the window (window.h) share both.
#pragma once

#include <cstdint>
#include <vector>

#include "components/devices/types.h"
#include "components/kernel/time.h"
#include "components/physics/types.h"
#include "viz/camera.h"
#include "viz/draw.h"
#include "viz/gl_api.h"
#include "viz/hand_skin.h"

namespace tactus::viz {

// A grasped object's state, as grasp.classifier reports it.
struct ObjectMark {
  int body = 0;  // scene body index
  bool held = false;
  double epsilon = 0;  // Ferrari-Canny epsilon of the hand's contacts (0 if not closed)
};

struct FrameSnapshot {
  Time t{};
  int64_t index = 0;                       // the renderer's activation index: the frame number
  std::vector<physics::BodyState> states;  // per scene body, in scene order
  physics::ContactList contacts;
  devices::Amplitudes amplitude{};  // thumb .. palm, 0..1
  std::vector<ObjectMark> objects;  // per observed object
  // Per scene hand: every link frame in W (hand.kinematics\' `links`), or empty.
  std::vector<std::vector<devices::Pose>> hand_links;
  // Per scene hand: the ghost (the tracked hand when the drawn one is simulated): its proxies'
  // states and link frames in W, each empty when not given.
  std::vector<std::vector<physics::BodyState>> ghost_proxies;
  std::vector<std::vector<devices::Pose>> ghost_links;
};

// Which overlays a frame carries.
struct Overlays {
  bool contacts = true, normals = true, vibration = true, time = true, grasps = true;
  double normal_length_m = 0.05;
  double ghost_alpha = 0.3;  // the ghost hand's opacity, 0..1
};

// Clears and draws the scene from `camera`, then the overlays: contacts, held objects
// highlighted (in a light tint, with "HELD EPS=…" beside them), vibration bars, time.
// `width_px` × `height_px` is the framebuffer. `skins` holds one skin per scene hand, or none:
// a hand with a skin and link frames in `frame` is drawn as its skin instead of its proxies.
// A hand's ghost (when `frame` has its proxies or links) is drawn after the scene, translucent
// (SceneDrawer::draw_ghost), as its skin when the hand has a skin and the ghost's link frames.
void render_frame(const GlApi& gl, const SceneDrawer& drawer, const Camera& camera, int width_px,
                  int height_px, const FrameSnapshot& frame, const Overlays& overlays,
                  std::vector<HandSkin>& skins);

}  // namespace tactus::viz
