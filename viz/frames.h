// viz.frames — an observer that renders the physics scene: headless (OSMesa or EGL) into one
// PNG per activation, DIR/frame_000000.png, frame_000001.png, ... (frame k shows the committed
// values at t = k / fps), and/or into a video through ffmpeg; or, with neither, it only keeps
// the last frame's content for a window (`tactus view`). It reads committed values only and
// never changes the run. Drawing and encoding happen on a thread of its own (frame_writer.h).
//
// Rate: `fps` (default 30 Hz); leave `rate:` out. A run of duration D writes ceil(D × fps)
// frames, the first at t = 0 (the half-open interval [0, D)). `tactus run --frames DIR` /
// `--video FILE` set `dir` / `video` and wire the inputs (wiring.h, docs/rendering.md).
//
// Ports:
//   in  <body>          physics.BodyState           unit ""   frame W
//       each dynamic and kinematic body of the scene that is not a hand's (default: its initial
//       state)
//   in  <body>_grasp    grasp.ObjectGrasp           unit ""   frame -
//       each dynamic body: drawn highlighted with its epsilon while held (default: not held)
//   in  <hand>_proxies  physics.HandProxies         unit ""   frame W
//       per scene hand: its proxies (default: none, drawn where the scene puts them)
//   in  <hand>_links    [{p_m: f64[3], q: f64[4]}]  unit ""   frame W
//       per scene hand: every link frame (17 devices.Pose, hand.kinematics' `links`), for the skin
//       (default: none)
//   in  <hand>_ghost_proxies  physics.HandProxies  unit ""   frame W
//       per scene hand: a ghost of it drawn translucent (the tracked hand when the drawn one is
//       physics.ode's simulated hand; default: none, no ghost)
//   in  <hand>_ghost_links    [{p_m: f64[3], q: f64[4]}]  unit ""   frame W
//       per scene hand: the ghost's link frames, for its skin (default: none)
//   in  contacts        physics.ContactList         unit ""   frame W
//       dots and normals (default none)
//   in  amplitude       f64[6]                      unit "1"  frame -
//       vibration per actuator, 0..1, thumb .. palm (default 0)
// Parameters:
//   scene            default ""         unit ""     range -
//       the scene file the physics instance reads (required; shapes and colours)
//   physics          default "world"    unit ""     range -
//       the physics.ode instance to observe (the CLI wires it)
//   dir              default ""         unit ""     range -
//       where to write the frames ("" = no PNG files); created if missing
//   video            default ""         unit ""     range -
//       a video file written through ffmpeg ("" = none)
//   backend          default "osmesa"   unit ""     range {osmesa, egl}
//       the headless OpenGL back-end
//   fps              default 30         unit "Hz"   range [1, inf)
//       frames per simulated second
//   width            default 1280       unit "px"   range [1, inf)
//       frame width
//   height           default 720        unit "px"   range [1, inf)
//       frame height
//   camera_fov_deg   default 45         unit "deg"  range (0, 180)
//       vertical field of view
//   camera_eye_m     default []         unit "m"    range 3 numbers
//       camera position in W ([]: viz::default_camera)
//   camera_target_m  default []         unit "m"    range 3 numbers
//       the point looked at, in W ([]: viz::default_camera)
//   camera_up        default [0, 0, 1]  unit "1"    range 3 numbers
//       the direction shown upwards, in W
//   camera_follow    default ""         unit ""     range -
//       a moving body: the camera moves with it ("" = fixed camera)
//   hand_skin        default ""         unit ""     range -
//       a folder with right.glb and left.glb (models/assets/hand): draw each hand as that skinned
//       mesh (hand_skin.h) once its links arrive ("" = proxies)
//   lighting         default true       unit ""     range -
//       false draws every body in its flat colour
//   show_contacts    default true       unit ""     range -
//       overlay: contact points
//   show_normals     default true       unit ""     range -
//       overlay: contact normals
//   show_grasps      default true       unit ""     range -
//       overlay: held objects, with their epsilon
//   show_vibration   default true       unit ""     range -
//       overlay: the six vibration bars
//   show_time        default true       unit ""     range -
//       overlay: the simulated time
//   normal_length_m  default 0.05       unit "m"    range (0, inf)
//       length of a contact normal's line
//   ghost_alpha      default 0.3        unit "1"    range [0, 1]
//       opacity of a hand's ghost (0: not drawn)
//   colours          default none       unit ""     range -
//       map body name -> [r, g, b] in 0..1 (default: draw.h's colour rules)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/grasp/types.h"
#include "components/kernel/component.h"
#include "components/physics/scene.h"
#include "components/physics/types.h"
#include "viz/camera.h"
#include "viz/draw.h"
#include "viz/frame.h"
#include "viz/frame_writer.h"

namespace tactus::viz {

// Creates `dir` if needed and checks that files can be made in it: "" if so, else the problem.
std::string prepare_frame_dir(const std::string& dir);
// "" if `file` can be created (its directory exists and is writable), else the problem.
std::string check_video_file(const std::string& file);

class Frames final : public Component {
 public:
  Frames(Config& cfg, const physics::SceneLoaders& loaders);
  void initialize(Context& ctx) override;
  void evaluate(Context& ctx) override;
  void finish() override;

  // For a window that shows this renderer's content (tactus view).
  const SceneDrawer& drawer() const { return *drawer_; }
  const Overlays& overlays() const { return overlays_; }
  // The schedule's camera, moved with the followed body's displacement in `frame`.
  Camera camera_at(const FrameSnapshot& frame) const;
  // The content of the last activation (the scene's initial state before the first).
  const FrameSnapshot& latest() const { return latest_; }
  // One skin per scene hand, or none (hand_skin unset): a window poses its own copies.
  const std::vector<HandSkin>& skins() const { return skins_; }

 private:
  physics::Scene scene_;
  Camera camera_;
  int follow_ = -1;  // scene body the camera follows, or -1
  Overlays overlays_;
  FrameOutput output_;
  std::unique_ptr<SceneDrawer> drawer_;
  std::unique_ptr<FrameWriter> writer_;
  std::vector<std::unique_ptr<Input<physics::BodyState>>> bodies_;   // per scene body; null if none
  std::vector<std::unique_ptr<Input<grasp::ObjectGrasp>>> grasps_;   // per scene body; null if none
  std::vector<std::unique_ptr<Input<physics::HandProxies>>> hands_;  // per scene hand
  std::vector<std::unique_ptr<Input<std::vector<devices::Pose>>>> links_;        // per scene hand
  std::vector<std::unique_ptr<Input<physics::HandProxies>>> ghost_hands_;        // per scene hand
  std::vector<std::unique_ptr<Input<std::vector<devices::Pose>>>> ghost_links_;  // per scene hand
  std::vector<HandSkin> skins_;
  Input<physics::ContactList> contacts_;
  Input<devices::Amplitudes> amplitude_;
  FrameSnapshot latest_;
};

}  // namespace tactus::viz
