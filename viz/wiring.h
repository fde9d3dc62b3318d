// How `tactus run --frames DIR` adds the renderer to a schedule before elaboration.
//
// If the schedule has an instance of viz.frames (where it sets the camera, colours and
// overlays), that one is used; otherwise an instance named `viz` is added with the default
// camera. Its parameters `dir` (absolute), `fps`, `width` and `height` are set from the
// request (and `video`, `backend`), and `scene` from the physics instance's when the schedule
// does not give it. The
// physics instance is the one the renderer's `physics` parameter names, else the schedule's
// only physics.ode instance. Then every renderer input that no connection feeds yet is
// connected:
//   physics.<body>  -> viz.<body>            each moving body that is not a hand's
//   (source of physics.<hand>_proxies) -> viz.<hand>_proxies   if the schedule feeds it
//   <that hand.kinematics>.links -> viz.<hand>_links             for the skin
//   physics.contacts -> viz.contacts
//   <haptics>.amplitude -> viz.amplitude     the first haptics.penetration instance, if any
//   <classifier>.<object> -> viz.<object>_grasp   each grasp.classifier's objects
// Problems (no or several physics instances, an uncreatable directory) are SpecErrors that
// start with "--frames" (or "--video": an unwritable file, no ffmpeg on PATH).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "components/kernel/schedule.h"
#include "components/physics/scene.h"

namespace tactus::viz {

struct FramesRequest {
  std::string dir = "";      // PNG frames here ("" = none)
  std::string video = "";    // a video through ffmpeg ("" = none); neither: wiring only (window)
  std::string backend = "";  // osmesa or egl ("" = the schedule's, else osmesa)
  std::optional<int64_t> fps = std::nullopt;                     // unset: the schedule's, else 30
  std::optional<std::array<int64_t, 2>> size_px = std::nullopt;  // width, height; unset: schedule's
};

// Parses "1280x720"; throws SpecError naming --size.
std::array<int64_t, 2> parse_size(const std::string& text);

void add_frames(Schedule& schedule, const FramesRequest& request,
                const physics::SceneLoaders& loaders);

}  // namespace tactus::viz
