#include "viz/wiring.h"

#include <filesystem>
#include <iterator>
#include <sstream>

#include "viz/draw.h"
#include "viz/frames.h"
#include "viz/video.h"

namespace tactus::viz {

namespace {

const SourceLoc kLoc{"--frames", 0, 0};

InstanceSpec* find_impl(Schedule& s, const std::string& impl, const std::string& what) {
  InstanceSpec* found = nullptr;
  for (auto& in : s.instances)
    if (in.impl == impl) {
      if (found != nullptr)
        throw SpecError("--frames: " + s.file + " has several " + impl + " instances ('" +
                        found->name + "', '" + in.name + "'); " + what);
      found = &in;
    }
  return found;
}

std::string text_param(const InstanceSpec& in, const char* key) {
  const YAML::Node v = in.params.IsMap() ? in.params[key] : YAML::Node();
  return v && v.IsScalar() ? v.Scalar() : "";
}

}  // namespace

std::array<int64_t, 2> parse_size(const std::string& text) {
  const auto x = text.find('x');
  try {
    size_t used_w = 0, used_h = 0;
    const std::string w = text.substr(0, x), h = x == std::string::npos ? "" : text.substr(x + 1);
    const int64_t width = std::stoll(w, &used_w), height = std::stoll(h, &used_h);
    if (used_w == w.size() && used_h == h.size() && width > 0 && height > 0) return {width, height};
  } catch (const std::exception&) {
  }
  throw SpecError("--size: expected WIDTHxHEIGHT in pixels, e.g. 1280x720, got '" + text + "'");
}

void add_frames(Schedule& s, const FramesRequest& request, const physics::SceneLoaders& loaders) {
  const auto absolute = [](const std::string& f) {
    return f.empty() ? f : std::filesystem::absolute(f).lexically_normal().string();
  };
  const std::string dir = absolute(request.dir), video = absolute(request.video);
  if (!dir.empty())
    if (const std::string problem = prepare_frame_dir(dir); !problem.empty())
      throw SpecError("--frames " + request.dir + ": " + problem);
  if (!video.empty()) {
    if (const std::string problem = check_video_file(video); !problem.empty())
      throw SpecError("--video " + request.video + ": " + problem);
    if (find_ffmpeg().empty()) throw SpecError(no_ffmpeg_message());
  }

  InstanceSpec* viz = find_impl(s, "viz.frames", "keep one");
  if (viz == nullptr) {
    for (const auto& in : s.instances)
      if (in.name == "viz")
        throw SpecError("--frames: " + s.file +
                        " already has an instance named 'viz'; add a viz.frames instance instead");
    InstanceSpec in;
    in.name = "viz";
    in.impl = "viz.frames";
    in.loc = in.impl_loc = in.rate_loc = kLoc;
    s.instances.push_back(std::move(in));
    viz = &s.instances.back();
  }
  if (!viz->params.IsMap()) viz->params = YAML::Node(YAML::NodeType::Map);

  const std::string physics_name = text_param(*viz, "physics");
  InstanceSpec* physics = nullptr;
  for (auto& in : s.instances)
    if (!physics_name.empty() && in.name == physics_name) physics = &in;
  if (physics_name.empty())
    physics = find_impl(s, "physics.ode", "name one with `physics:` on a viz.frames instance");
  if (physics == nullptr)
    throw SpecError(
        "--frames: " + s.file + " has no " +
        (physics_name.empty() ? "physics.ode instance" : "instance named '" + physics_name + "'") +
        " to draw");
  std::string scene = text_param(*viz, "scene");
  if (scene.empty()) scene = text_param(*physics, "scene");
  if (scene.empty())
    throw SpecError("--frames: instance '" + physics->name + "' names no scene file");

  YAML::Node params = viz->params;  // a handle: writes go to the instance's map
  params["dir"] = dir;
  params["video"] = video;
  if (!request.backend.empty()) params["backend"] = request.backend;
  params["scene"] = scene;
  params["physics"] = physics->name;
  if (request.fps) params["fps"] = *request.fps;
  if (request.size_px) {
    params["width"] = (*request.size_px)[0];
    params["height"] = (*request.size_px)[1];
  }

  const std::string viz_name = viz->name, physics_inst = physics->name;
  auto connect = [&](const std::string& inst, const std::string& port, const std::string& input) {
    for (const auto& c : s.connections)
      if (c.to.instance == viz_name && c.to.port == input) return;
    s.connections.push_back({{inst, port, kLoc}, {viz_name, input, kLoc}, false, kLoc});
  };
  const physics::Scene sc = physics::load_scene(s.resolve(scene), loaders);
  const std::vector<bool> in_hand = hand_bodies(sc);
  for (size_t i = 0; i < sc.bodies.size(); ++i)
    if (!sc.bodies[i].is_static && !in_hand[i])
      connect(physics_inst, sc.bodies[i].name, sc.bodies[i].name);
  for (const auto& h : sc.hands) {
    const std::string input = h.name + "_proxies";
    for (const auto& c : std::vector<ConnectionSpec>(s.connections))  // a copy: connect() appends
      if (c.to.instance == physics_inst && c.to.port == input) {
        connect(c.from.instance, c.from.port, input);
        for (const auto& in : s.instances)
          if (in.name == c.from.instance && in.impl == "hand.kinematics")
            connect(in.name, "links", h.name + "_links");
      }
  }
  connect(physics_inst, "contacts", "contacts");
  for (const auto& in : s.instances)
    if (in.impl == "haptics.penetration") {
      connect(in.name, "amplitude", "amplitude");
      break;
    }
  // Each classifier's objects: the ones its `objects` names, else every dynamic body.
  for (const auto& in : std::vector<InstanceSpec>(s.instances)) {
    if (in.impl != "grasp.classifier") continue;
    std::istringstream names(text_param(in, "objects"));
    std::vector<std::string> objects{std::istream_iterator<std::string>(names), {}};
    if (objects.empty())
      for (size_t i = 0; i < sc.bodies.size(); ++i)
        if (!sc.bodies[i].is_static && !sc.bodies[i].kinematic && !in_hand[i])
          objects.push_back(sc.bodies[i].name);
    for (const auto& o : objects) connect(in.name, o, o + "_grasp");
  }
}

}  // namespace tactus::viz
