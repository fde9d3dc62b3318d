// viz.frames end to end: what a frame shows, how many frames a run writes, that the same run
// writes the same bytes, and that rendering never changes the simulation.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_helpers.h"
#include "viz/camera.h"
#include "viz/viz_support.h"

namespace tactus::test {
namespace {

// A red box and a sphere floating (no gravity) in front of a fixed camera, no ground.
std::string write_box_schedule(const std::string& dir, const std::string& duration, bool lit) {
  const std::string scene = dir + "/scene.yaml", schedule = dir + "/frames.yaml";
  std::ofstream(scene) << "gravity_m_s2: [0, 0, 0]\n"
                          "bodies:\n"
                          "  - {name: box, shape: box, size_m: [0.4, 0.4, 0.4], p_m: [0, 0, 0.5]}\n"
                          "  - {name: ball, shape: sphere, radius_m: 0.2, p_m: [1, 0, 0.5]}\n";
  std::ofstream(schedule)
      << "tactus: 1\n"
         "run: {duration: "
      << duration
      << ", seed: 1}\n"
         "instances:\n"
         "  - name: world\n"
         "    impl: physics.ode\n"
         "    params: {scene: scene.yaml}\n"
         "  - name: cam\n"
         "    impl: viz.frames\n"
         "    params: {camera_eye_m: [0.5, -3, 0.5], camera_target_m: [0.5, 0, 0.5],\n"
         "             show_contacts: false, show_normals: false, show_vibration: false,\n"
         "             show_time: false, lighting: "
      << (lit ? "true" : "false") << ", colours: {box: [1, 0, 0]}}\n";
  return schedule;
}

viz::Camera box_camera() {
  viz::Camera c;
  c.eye_m = {0.5, -3, 0.5};
  c.target_m = {0.5, 0, 0.5};
  return c;
}

TEST(VizFrames, PixelAtABodysProjectedCentreHasItsColourAndTheBackgroundIsElsewhere) {
  const std::string dir = fresh_dir("scene"), out = dir + "/frames";
  System sys = frames_system(write_box_schedule(dir, "0.1 s", false),
                             {.dir = out, .fps = 10, .size_px = {{320, 180}}});
  run_system(sys);
  ASSERT_EQ(frame_files(out).size(), 1u);
  const Image img = read_png(out + "/frame_000000.png");
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 180);
  const viz::Camera cam = box_camera();
  const auto box = viz::project(cam, 320, 180, {0, 0, 0.5});
  const auto ball = viz::project(cam, 320, 180, {1, 0, 0.5});
  ASSERT_TRUE(box && ball);
  EXPECT_EQ(img.at(int((*box)[0]), int((*box)[1])), (viz::Colour{255, 0, 0}));
  EXPECT_EQ(img.at(int((*ball)[0]), int((*ball)[1])), viz::colour_from_name("ball"));
  const viz::Colour background = viz::SceneStyle{}.background;
  EXPECT_EQ(img.at(2, 2), background);
  EXPECT_EQ(img.at(160, 20), background);  // above both bodies
  EXPECT_EQ(img.at(317, 177), background);
}

TEST(VizFrames, LightingShadesABodyInItsHue) {
  const std::string dir = fresh_dir("scene"), out = dir + "/frames";
  System sys = frames_system(write_box_schedule(dir, "0.1 s", true),
                             {.dir = out, .fps = 10, .size_px = {{320, 180}}});
  run_system(sys);
  const Image img = read_png(out + "/frame_000000.png");
  const auto box = viz::project(box_camera(), 320, 180, {0, 0, 0.5});
  ASSERT_TRUE(box);
  const viz::Colour c = img.at(int((*box)[0]), int((*box)[1]));
  EXPECT_GT(c.r, 120);
  EXPECT_LT(c.r, 255);  // the light is not straight on the face
  EXPECT_EQ(c.g, 0);
  EXPECT_EQ(c.b, 0);
}

// Frame k shows t = k / fps; a run of [0, D) has ceil(D × fps) of them.
TEST(VizFrames, FrameCountIsTheDurationTimesFpsRoundedUp) {
  for (const auto& [duration, fps, frames] : std::vector<std::tuple<std::string, int64_t, size_t>>{
           {"1 s", 30, 30}, {"0.11 s", 10, 2}, {"0.1 s", 10, 1}, {"0.25 s", 24, 6}}) {
    const std::string dir = fresh_dir("count"), out = dir + "/frames";
    System sys = frames_system(write_box_schedule(dir, duration, true),
                               {.dir = out, .fps = fps, .size_px = {{64, 36}}});
    run_system(sys);
    EXPECT_EQ(frame_files(out).size(), frames) << duration << " at " << fps << " fps";
  }
}

TEST(VizFrames, TwoIdenticalRunsWriteIdenticalBytes) {
  const std::string schedule = source_path("schedules/hand.yaml");
  std::vector<std::string> outs;
  for (const char* name : {"a", "b"}) {
    outs.push_back(fresh_dir(name));
    System sys = frames_system(schedule, {.dir = outs.back(), .fps = 20, .size_px = {{320, 180}}});
    run_system(sys, "", Time{Duration::millis(1700).ns});
  }
  const auto files = frame_files(outs[0]);
  ASSERT_EQ(files.size(), 34u);
  ASSERT_EQ(frame_files(outs[1]), files);
  for (const auto& f : files)
    EXPECT_EQ(file_text(outs[0] + "/" + f), file_text(outs[1] + "/" + f)) << f;
  // The thumb presses from 1.4 s: the last frames differ from the first.
  EXPECT_NE(file_text(outs[0] + "/" + files.front()), file_text(outs[0] + "/" + files.back()));
}

// Every simulated instance's digest (its outputs and events) is the same with the renderer.
TEST(VizFrames, RenderingDoesNotChangeTheSimulation) {
  const std::string schedule = source_path("schedules/hand.yaml");
  const Time until{Duration::millis(1700).ns};
  System plain = elaborate(load_schedule(schedule), viz_registry());
  const RunResult a = run_system(plain, "", until);
  System drawn =
      frames_system(schedule, {.dir = fresh_dir("frames"), .fps = 30, .size_px = {{160, 90}}});
  const RunResult b = run_system(drawn, "", until);
  ASSERT_EQ(drawn.instances.size(), plain.instances.size() + 1);
  for (size_t i = 0; i < plain.instances.size(); ++i) {
    ASSERT_EQ(drawn.instances[i].name, plain.instances[i].name);
    EXPECT_EQ(b.instance_digests[i], a.instance_digests[i]) << plain.instances[i].name;
  }
  EXPECT_EQ(b.events.size(), a.events.size());
}

// The run digest leaves observers out (their wiring and the instants only they see), so
// rendering frames does not change it.
TEST(VizFrames, RunDigestIsTheSameWithAndWithoutFrames) {
  const std::string schedule = source_path("schedules/hand.yaml");
  const Time until{Duration::millis(500).ns};
  System plain = elaborate(load_schedule(schedule), viz_registry());
  System drawn =
      frames_system(schedule, {.dir = fresh_dir("frames"), .fps = 30, .size_px = {{160, 90}}});
  EXPECT_EQ(run_system(drawn, "", until).digest, run_system(plain, "", until).digest);
}

// A renderer declared first, before every simulated instance, changes no digest either: the
// run digest names instances by their index among the simulated ones.
TEST(VizFrames, ARendererDeclaredFirstChangesNoDigest) {
  const std::string file = source_path("schedules/hand.yaml");
  std::string text = file_text(file);
  const std::string first = "instances:\n";
  ASSERT_NE(text.find(first), std::string::npos);
  const std::string with = std::string(text).replace(
      text.find(first), first.size(),
      first + "  - {name: camera, impl: viz.frames, params: {scene: scenes/hand_touch.yaml}}\n");
  const Time until{Duration::millis(500).ns};
  System plain = elaborate(parse_schedule(text, file), viz_registry());
  System drawn = elaborate(parse_schedule(with, file), viz_registry());
  ASSERT_EQ(drawn.instances.size(), plain.instances.size() + 1);
  EXPECT_EQ(run_system(drawn, "", until).digest, run_system(plain, "", until).digest);
}

}  // namespace
}  // namespace tactus::test
