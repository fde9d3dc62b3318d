#include "viz/frames.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "components/kernel/yaml_util.h"
#include "viz/video.h"

namespace tactus::viz {

namespace {

SceneStyle style_of(Config& cfg, bool lighting) {
  SceneStyle style;
  style.lighting = lighting;
  const YAML::Node* colours =
      cfg.tree("colours", "map", "body name -> [r, g, b] in 0..1 (default: docs/rendering.md)");
  if (colours == nullptr) return style;
  if (!colours->IsMap()) cfg.fail("colours", "expected a map of body name -> [r, g, b]");
  for (auto it = colours->begin(); it != colours->end(); ++it) {
    const std::string name = it->first.Scalar();
    const YAML::Node v = it->second;  // a copy: the iterator yields a temporary pair
    const std::string what = "colour of '" + name + "'";
    if (!v.IsSequence() || v.size() != 3)
      throw SpecError(loc_of(cfg.file(), v), what + ": expected [r, g, b], got " + yaml_kind(v));
    uint8_t rgb[3];
    for (size_t k = 0; k < 3; ++k) {
      const double x = yaml_number(cfg.file(), v[k], what);
      if (!(x >= 0 && x <= 1))
        throw SpecError(loc_of(cfg.file(), v[k]), what + ": each channel must be in 0..1");
      rgb[k] = static_cast<uint8_t>(std::lround(x * 255));
    }
    style.colours[name] = {rgb[0], rgb[1], rgb[2]};
  }
  return style;
}

}  // namespace

std::string prepare_frame_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create the frame directory " + dir + ": " + ec.message();
  if (!std::filesystem::is_directory(dir)) return dir + " is not a directory";
  if (access(dir.c_str(), W_OK | X_OK) != 0)
    return "cannot write frames into " + dir + ": permission denied";
  return "";
}

std::string check_video_file(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::absolute(file).parent_path();
  if (!std::filesystem::is_directory(parent))
    return "cannot write the video " + file + ": " + parent.string() + " is not a directory";
  if (access(parent.c_str(), W_OK | X_OK) != 0)
    return "cannot write the video " + file + ": permission denied in " + parent.string();
  return "";
}

Frames::Frames(Config& cfg, const physics::SceneLoaders& loaders)
    : Component(cfg),
      contacts_(this, {"contacts", "", "W", "contacts to draw as dots and normals"},
                physics::ContactList{}),
      amplitude_(this, {"amplitude", "1", "", "vibration per actuator, 0..1 (thumb .. palm)"},
                 devices::Amplitudes{}) {
  const std::string file = cfg.path("scene", "", "the scene file the physics instance reads");
  cfg.text("physics", "world", "the physics.ode instance whose ports `--frames` connects");
  output_.dir = cfg.path("dir", "", "directory for frame_NNNNNN.png (\"\" = no PNG files)");
  output_.video = cfg.path("video", "", "video file written through ffmpeg (\"\" = none)");
  output_.backend = cfg.choice("backend", {"osmesa", "egl"}, "osmesa",
                               "headless OpenGL (docs/rendering.md)") == "egl"
                        ? Backend::kEgl
                        : Backend::kOsMesa;
  const int64_t fps = cfg.integer("fps", 30, "Hz", "frames per simulated second", between(1, 1000));
  const int64_t width = cfg.integer("width", 1280, "px", "frame width", between(1, 16384));
  const int64_t height = cfg.integer("height", 720, "px", "frame height", between(1, 16384));
  const double fov_deg =
      cfg.number("camera_fov_deg", 45, "deg", "vertical field of view", strictly_between(0, 180));
  const auto eye = cfg.numbers("camera_eye_m", {}, "m", "camera position in W (default: auto)");
  const auto target =
      cfg.numbers("camera_target_m", {}, "m", "point looked at in W (default: auto)");
  const auto up = cfg.numbers("camera_up", {0, 0, 1}, "1", "the direction shown upwards, in W");
  const std::string follow =
      cfg.text("camera_follow", "", "a moving body the camera moves with (\"\" = fixed)");
  const std::string skin_dir = cfg.path(
      "hand_skin", "", "folder of right.glb/left.glb: draw hands skinned (\"\" = proxies)");
  const bool lighting = cfg.flag("lighting", true, "false: every body in its flat colour");
  overlays_.contacts = cfg.flag("show_contacts", true, "draw contact points");
  overlays_.normals = cfg.flag("show_normals", true, "draw contact normals");
  overlays_.grasps = cfg.flag("show_grasps", true, "highlight held objects, with their epsilon");
  overlays_.vibration = cfg.flag("show_vibration", true, "draw the six vibration bars");
  overlays_.time = cfg.flag("show_time", true, "draw the simulated time");
  overlays_.normal_length_m =
      cfg.number("normal_length_m", 0.05, "m", "length of a contact normal");
  overlays_.ghost_alpha = cfg.number("ghost_alpha", 0.3, "1",
                                     "opacity of a hand's ghost (0: not drawn)", between(0, 1));
  SceneStyle style = style_of(cfg, lighting);
  if (file.empty()) cfg.fail("scene", "required: the physics instance's scene file");
  for (const auto* v : {&eye, &target})
    if (!v->empty() && v->size() != 3)
      cfg.fail(v == &eye ? "camera_eye_m" : "camera_target_m", "expected [x, y, z] or nothing");
  if (up.size() != 3) cfg.fail("camera_up", "expected [x, y, z]");
  if (!output_.dir.empty())
    if (const std::string problem = prepare_frame_dir(output_.dir); !problem.empty())
      cfg.fail("dir", problem);
  if (!output_.video.empty()) {
    if (const std::string problem = check_video_file(output_.video); !problem.empty())
      cfg.fail("video", problem);
    output_.ffmpeg = find_ffmpeg();
    if (output_.ffmpeg.empty()) cfg.fail("video", no_ffmpeg_message());
  }
  output_.width_px = static_cast<int>(width);
  output_.height_px = static_cast<int>(height);
  output_.fps = static_cast<int>(fps);

  scene_ = physics::load_scene(file, loaders);
  camera_ = default_camera(scene_, fov_deg);
  if (!eye.empty()) camera_.eye_m = {eye[0], eye[1], eye[2]};
  if (!target.empty()) camera_.target_m = {target[0], target[1], target[2]};
  camera_.up = {up[0], up[1], up[2]};
  if (camera_.distance_m() == 0) cfg.fail("camera_eye_m", "must differ from camera_target_m");
  drawer_ = std::make_unique<SceneDrawer>(scene_, std::move(style));
  latest_.states = drawer_->initial_states();

  const std::vector<bool> in_hand = hand_bodies(scene_);
  for (const auto& h : scene_.hands) {
    hands_.push_back(std::make_unique<Input<physics::HandProxies>>(
        this, PortSpec{h.name + "_proxies", "", "W", "the proxies of hand " + h.name},
        physics::HandProxies{}));
    links_.push_back(std::make_unique<Input<std::vector<devices::Pose>>>(
        this, PortSpec{h.name + "_links", "", "W", "every link frame of hand " + h.name},
        std::vector<devices::Pose>{}));
    ghost_hands_.push_back(std::make_unique<Input<physics::HandProxies>>(
        this,
        PortSpec{h.name + "_ghost_proxies", "", "W",
                 "the proxies of hand " + h.name + "'s ghost, drawn translucent"},
        physics::HandProxies{}));
    ghost_links_.push_back(std::make_unique<Input<std::vector<devices::Pose>>>(
        this,
        PortSpec{h.name + "_ghost_links", "", "W",
                 "every link frame of hand " + h.name + "'s ghost, for its skin"},
        std::vector<devices::Pose>{}));
    if (!skin_dir.empty())
      skins_.emplace_back(
          (std::filesystem::path(skin_dir) / (h.left ? "left.glb" : "right.glb")).string(),
          hand::HandDimensions{h.length_m, h.breadth_m,
                               h.left ? devices::Hand::kLeft : devices::Hand::kRight});
  }
  latest_.hand_links.resize(scene_.hands.size());
  latest_.ghost_proxies.resize(scene_.hands.size());
  latest_.ghost_links.resize(scene_.hands.size());
  for (size_t i = 0; i < scene_.bodies.size(); ++i) {
    const physics::Body& b = scene_.bodies[i];
    const bool moving = !b.is_static && !in_hand[i];
    if (moving && b.name == follow) follow_ = static_cast<int>(i);
    bodies_.push_back(
        moving ? std::make_unique<Input<physics::BodyState>>(
                     this, PortSpec{b.name, "", "W", "pose of body " + b.name}, latest_.states[i])
               : nullptr);
    grasps_.push_back(moving && !b.kinematic
                          ? std::make_unique<Input<grasp::ObjectGrasp>>(
                                this, PortSpec{b.name + "_grasp", "", "", "grasp of " + b.name},
                                grasp::ObjectGrasp{})
                          : nullptr);
  }
  if (!follow.empty() && follow_ < 0)
    cfg.fail("camera_follow", "no moving body named '" + follow + "' in " + file);
  set_default_rate(Rate(fps));
  set_observer();
}

Camera Frames::camera_at(const FrameSnapshot& frame) const {
  if (follow_ < 0) return camera_;
  const auto& now = frame.states[static_cast<size_t>(follow_)].p_m;
  const auto& start = drawer_->initial_states()[static_cast<size_t>(follow_)].p_m;
  Camera c = camera_;
  for (size_t a = 0; a < 3; ++a) {
    c.eye_m[a] += now[a] - start[a];
    c.target_m[a] += now[a] - start[a];
  }
  return c;
}

void Frames::initialize(Context&) {
  if (!output_.dir.empty() || !output_.video.empty())
    writer_ = std::make_unique<FrameWriter>(*drawer_, skins_, overlays_, output_);
}

void Frames::evaluate(Context& ctx) {
  FrameSnapshot& f = latest_;
  f.t = ctx.now();
  f.index = ctx.activation();
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i]) f.states[i] = bodies_[i]->get();
  for (size_t h = 0; h < hands_.size(); ++h) {
    const auto& proxies = hands_[h]->get().bodies;
    const auto& spec = scene_.hands[h];
    if (proxies.size() != static_cast<size_t>(spec.body_count)) continue;
    for (int j = 0; j < spec.body_count; ++j)
      f.states[static_cast<size_t>(spec.first_body + j)] = proxies[static_cast<size_t>(j)];
    f.hand_links[h] = links_[h]->get();
  }
  for (size_t h = 0; h < hands_.size(); ++h) {
    f.ghost_proxies[h] = ghost_hands_[h]->get().bodies;
    f.ghost_links[h] = ghost_links_[h]->get();
  }
  f.objects.clear();
  for (size_t i = 0; i < grasps_.size(); ++i)
    if (grasps_[i] && grasps_[i]->get().held)
      f.objects.push_back({static_cast<int>(i), true, grasps_[i]->get().epsilon});
  f.contacts = contacts_.get();
  f.amplitude = amplitude_.get();
  if (writer_) writer_->push(f, camera_at(f));
}

void Frames::finish() {
  if (writer_) writer_->finish();
}

}  // namespace tactus::viz
