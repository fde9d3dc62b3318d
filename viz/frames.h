// viz.frames — an observer that renders the physics scene headless (OSMesa) and writes one PNG
// per activation: DIR/frame_000000.png, frame_000001.png, ... (frame k shows the committed
// values at t = k / fps). It reads committed values only and never changes the run.
//
// Rate: `fps` (default 30 Hz); leave `rate:` out. A run of duration D writes ceil(D × fps)
// frames, the first at t = 0 (the half-open interval [0, D)). With `dir` empty the instance
// draws nothing and needs no OSMesa: `tactus run --frames DIR` sets it (docs/rendering.md).
//
//   in  <body>          physics.BodyState   unit "SI" frame W  each dynamic and kinematic body
//                                                              of the scene that is not a
//                                                              hand's (default: its initial
//                                                              state)
//   in  <hand>_proxies  physics.HandProxies unit "SI" frame W  per scene hand: its proxies
//                                                              (default: none, drawn where the
//                                                              scene puts them)
//   in  contacts        physics.ContactList unit "SI" frame W  dots and normals (default none)
//   in  amplitude       f64[6]              unit "1"  frame -  vibration per actuator, 0..1,
//                                                              thumb .. palm (default 0)
//
// Parameters:
//   scene            the scene file the physics instance reads (required; shapes and colours)
//   physics          the physics.ode instance to observe (default "world"; the CLI wires it)
//   dir              where to write the frames ("" = draw nothing); created if missing
//   fps              frames per simulated second (default 30)
//   width, height    pixels (default 1280 × 720)
//   camera_eye_m, camera_target_m, camera_up   in W (default: viz::default_camera)
//   camera_fov_deg   vertical field of view (default 45)
//   colours          map body name -> [r, g, b] in 0..1 (default: draw.h's colour rules)
//   lighting         false draws every body in its flat colour (default true)
//   show_contacts, show_normals, show_vibration, show_time   overlays (default true each)
//   normal_length_m  length of a contact normal's line (default 0.05 m)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "devices/types.h"
#include "kernel/component.h"
#include "physics/scene.h"
#include "physics/types.h"
#include "viz/camera.h"
#include "viz/draw.h"
#include "viz/osmesa_context.h"

namespace tactus::viz {

// Creates `dir` if needed and checks that files can be made in it: "" if so, else the problem.
std::string prepare_frame_dir(const std::string& dir);

class Frames final : public Component {
 public:
  Frames(Config& cfg, const physics::SceneLoaders& loaders);
  void initialize(Context& ctx) override;
  void evaluate(Context& ctx) override;

 private:
  struct Show {
    bool contacts, normals, vibration, time;
  };
  physics::Scene scene_;
  std::string dir_;
  int width_px_, height_px_;
  Camera camera_;
  Show show_;
  double normal_length_m_;
  std::unique_ptr<SceneDrawer> drawer_;
  std::unique_ptr<OsMesaContext> context_;
  std::vector<std::unique_ptr<Input<physics::BodyState>>> bodies_;   // per scene body; null if none
  std::vector<std::unique_ptr<Input<physics::HandProxies>>> hands_;  // per scene hand
  Input<physics::ContactList> contacts_;
  Input<devices::Amplitudes> amplitude_;
  std::vector<physics::BodyState> states_;  // per scene body, for the current frame
};

}  // namespace tactus::viz
