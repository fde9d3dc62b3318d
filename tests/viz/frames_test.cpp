// viz.frames end to end: what a frame shows, how many frames a run writes, that the same run
// writes the same bytes, and that rendering never changes the simulation.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"
#include "viz/camera.h"
#include "tests/support/viz_support.h"

namespace tactus::test {
namespace {

// A red box and a sphere floating (no gravity) in front of a fixed camera, no ground; the ball
// moves along +x at 2 m/s. `extra` is appended to the camera's parameters, `tail` to the file.
std::string write_box_schedule(const std::string& dir, const std::string& duration, bool lit,
                               const std::string& extra = "", const std::string& tail = "") {
  const std::string scene = dir + "/scene.yaml", schedule = dir + "/frames.yaml";
  std::ofstream(scene)
      << "gravity_m_s2: [0, 0, 0]\n"
         "bodies:\n"
         "  - {name: box, shape: box, size_m: [0.4, 0.4, 0.4], p_m: [0, 0, 0.5]}\n"
         "  - {name: ball, shape: sphere, radius_m: 0.2, p_m: [1, 0, 0.5], v_m_s: [2, 0, 0]}\n";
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
      << (lit ? "true" : "false") << ", colours: {box: [1, 0, 0]}" << extra << "}\n"
      << tail;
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
  System plain = elaborate(load_schedule(schedule), test_registry());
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
  System plain = elaborate(load_schedule(schedule), test_registry());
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
  System plain = elaborate(parse_schedule(text, file), test_registry());
  System drawn = elaborate(parse_schedule(with, file), test_registry());
  ASSERT_EQ(drawn.instances.size(), plain.instances.size() + 1);
  EXPECT_EQ(run_system(drawn, "", until).digest, run_system(plain, "", until).digest);
}

// A held object is drawn halfway to (255, 225, 70), with "HELD EPS=…" in (255, 240, 163) to the
// right of its centre; before the grasp it has its own colour.
TEST(VizFrames, AHeldObjectIsHighlightedWithItsEpsilon) {
  const std::string dir = fresh_dir("held"), out = dir + "/frames";
  const std::string schedule = write_box_schedule(
      dir, "0.3 s", false, "",
      "timeline:\n  - {at: 0.15 s, set: cam.box_grasp, value: [1, 1, 0.25, 0, 0]}\n");
  System sys = frames_system(schedule, {.dir = out, .fps = 10, .size_px = {{320, 180}}});
  run_system(sys);
  ASSERT_EQ(frame_files(out).size(), 3u);
  const auto box = viz::project(box_camera(), 320, 180, {0, 0, 0.5});
  ASSERT_TRUE(box);
  const int x = int((*box)[0]), y = int((*box)[1]);
  EXPECT_EQ(read_png(out + "/frame_000001.png").at(x - 10, y + 10), (viz::Colour{255, 0, 0}));
  const Image held = read_png(out + "/frame_000002.png");
  EXPECT_EQ(held.at(x - 10, y + 10), (viz::Colour{255, 113, 35}));  // (0 + 225) / 2 rounded up
  // The label's first glyph, H, fills its left column: font pixels of 3 x 3 from (x+16, y-8).
  EXPECT_EQ(held.at(x + 17, y - 6), (viz::Colour{255, 240, 163}));
}

// camera_follow moves the camera with a body: the moving ball stays where it was in the image.
TEST(VizFrames, ACameraThatFollowsABodyKeepsItInPlace) {
  const auto ball_pixel_in_last_frame = [](const std::string& extra) {
    const std::string dir = fresh_dir("follow"), out = dir + "/frames";
    System sys = frames_system(write_box_schedule(dir, "0.3 s", false, extra),
                               {.dir = out, .fps = 10, .size_px = {{320, 180}}});
    run_system(sys);
    const auto ball = viz::project(box_camera(), 320, 180, {1, 0, 0.5});  // where it starts
    EXPECT_TRUE(ball);
    return read_png(out + "/frame_000002.png").at(int((*ball)[0]), int((*ball)[1]));
  };
  // At 0.2 s the ball has moved 0.4 m, twice its radius.
  EXPECT_EQ(ball_pixel_in_last_frame(""), viz::SceneStyle{}.background);
  EXPECT_EQ(ball_pixel_in_last_frame(", camera_follow: ball"), viz::colour_from_name("ball"));
}

TEST(VizFrames, FollowingAnUnknownBodyIsRefusedWithFileAndLine) {
  const std::string dir = fresh_dir("follow_bad");
  try {
    frames_system(write_box_schedule(dir, "0.3 s", false, ", camera_follow: bal"),
                  {.dir = dir + "/f"});
    FAIL() << "no error";
  } catch (const SpecError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(dir + "/frames.yaml:11:", 0), 0u) << what;
    const std::string tail =
        "instance 'cam', parameter 'camera_follow': no moving body named "
        "'bal' in " +
        dir + "/scene.yaml";
    EXPECT_EQ(what.substr(what.size() - std::min(what.size(), tail.size())), tail);
  }
}

// A frame that cannot be written stops the run with the file's name, from the writer's thread.
TEST(VizFrames, AFrameThatCannotBeWrittenIsARunError) {
  const std::string dir = fresh_dir("gone"), out = dir + "/frames";
  System sys = frames_system(write_box_schedule(dir, "0.3 s", false),
                             {.dir = out, .fps = 10, .size_px = {{64, 36}}});
  std::filesystem::remove_all(out);  // after the check at elaboration, before the run
  try {
    run_system(sys);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + out + "/frame_000000.png: No such file or directory");
  }
}

// With hand_skin the hand is drawn as the skinned mesh posed by hand.kinematics' links instead
// of its proxies: a different picture, in the same place (the skin lies on the proxies).
TEST(VizFrames, ASkinnedHandIsDrawnWhereItsProxiesAre) {
  const auto skin_pixels = [](bool skinned) {
    std::string text = file_text(source_path("schedules/hand.yaml"));
    const std::string scenes = source_path("schedules/scenes/");
    for (size_t at = text.find("scenes/"); at != std::string::npos;
         at = text.find("scenes/", at + scenes.size()))
      text.replace(at, 7, scenes);
    const std::string first = "instances:\n";
    text.replace(text.find(first), first.size(),
                 first + "  - {name: camera, impl: viz.frames, params: {lighting: false, " +
                     "camera_eye_m: [0.3, -0.6, 0.6], camera_target_m: [0.2, 0, 0.45], " +
                     "show_time: false, show_vibration: false, show_contacts: false, " +
                     "show_normals: false" +
                     (skinned ? ", hand_skin: " + source_path("models/assets/hand") : "") + "}}\n");
    const std::string dir = fresh_dir(skinned ? "skin" : "proxies");
    std::ofstream(dir + "/hand.yaml") << text;
    System sys =
        frames_system(dir + "/hand.yaml", {.dir = dir + "/f", .fps = 10, .size_px = {{320, 180}}});
    run_system(sys, "", Time{Duration::millis(1000).ns});
    const Image img = read_png(dir + "/f/frame_000009.png");
    std::vector<char> hand(img.rgb.size() / 3);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        hand[size_t(y * img.width + x)] = img.at(x, y) == viz::SceneStyle{}.hand;
    return hand;
  };
  const std::vector<char> proxies = skin_pixels(false), skin = skin_pixels(true);
  size_t both = 0, either = 0, n_proxies = 0, n_skin = 0;
  for (size_t i = 0; i < skin.size(); ++i) {
    both += proxies[i] && skin[i];
    either += proxies[i] || skin[i];
    n_proxies += proxies[i];
    n_skin += skin[i];
  }
  ASSERT_GT(n_proxies, 500u);
  ASSERT_GT(n_skin, 500u);
  EXPECT_NE(skin, proxies);
  // Measured 0.83 (1890 of 2269 pixels); the skin is meatier than the capsules and the palm.
  EXPECT_GT(double(both) / double(either), 0.5) << both << " of " << either;
}

// A mesh imported from a model file is drawn in its materials' colours (here a VRML file with
// a red and a blue box), unless the schedule gives the body a colour.
TEST(VizFrames, AnImportedMeshIsDrawnInItsMaterialsColours) {
  const auto pixels = [](const std::string& extra) {
    const std::string dir = fresh_dir("materials"), out = dir + "/frames";
    std::ofstream(dir + "/two.wrl")
        << "#VRML V2.0 utf8\n"
           "Transform { translation -0.3 0 0 children [ Shape { appearance Appearance {\n"
           "  material Material { diffuseColor 1 0 0 } } geometry Box { size 0.4 0.4 0.4 } } ] }\n"
           "Transform { translation 0.3 0 0 children [ Shape { appearance Appearance {\n"
           "  material Material { diffuseColor 0 0 1 } } geometry Box { size 0.4 0.4 0.4 } } ] }\n";
    std::ofstream(dir + "/scene.yaml")
        << "gravity_m_s2: [0, 0, 0]\n"
           "bodies:\n"
           "  - {name: pair, shape: mesh, mesh: two.wrl, p_m: [0, 0, 0.5], kinematic: true}\n";
    std::ofstream(dir + "/s.yaml")
        << "tactus: 1\nrun: {duration: 0.1 s}\ninstances:\n"
           "  - {name: world, impl: physics.ode, params: {scene: scene.yaml}}\n"
           "  - {name: cam, impl: viz.frames, params: {camera_eye_m: [0, -3, 0.5],\n"
           "     camera_target_m: [0, 0, 0.5], lighting: false, show_contacts: false,\n"
           "     show_normals: false, show_vibration: false, show_time: false" +
               extra + "}}\n";
    System sys = frames_system(dir + "/s.yaml", {.dir = out, .fps = 10, .size_px = {{320, 180}}});
    run_system(sys);
    viz::Camera c;
    c.eye_m = {0, -3, 0.5};
    c.target_m = {0, 0, 0.5};
    const Image img = read_png(out + "/frame_000000.png");
    std::array<viz::Colour, 2> at;
    for (int k = 0; k < 2; ++k) {
      const auto p = viz::project(c, 320, 180, {k == 0 ? -0.3 : 0.3, 0, 0.5});
      EXPECT_TRUE(p);
      at[size_t(k)] = img.at(int((*p)[0]), int((*p)[1]));
    }
    return at;
  };
  const auto from_file = pixels("");
  EXPECT_EQ(from_file[0], (viz::Colour{255, 0, 0}));
  EXPECT_EQ(from_file[1], (viz::Colour{0, 0, 255}));
  const auto given = pixels(", colours: {pair: [0, 1, 0]}");
  EXPECT_EQ(given[0], (viz::Colour{0, 255, 0}));
  EXPECT_EQ(given[1], (viz::Colour{0, 255, 0}));
}

}  // namespace
}  // namespace tactus::test
