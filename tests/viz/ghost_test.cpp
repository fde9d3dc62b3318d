// viz.frames' ghost of a hand (<hand>_ghost_proxies, <hand>_ghost_links): drawn translucent
// over the scene where the ghost is, nothing else changes; a frame without it is unchanged.
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"
#include "tests/support/viz_support.h"

namespace tactus::test {
namespace {

enum class Wiring { kNoGhost, kGhost, kDrawnAtGhost };

// An open right hand floating (no gravity, no ground) in front of a side camera, flat colours.
// A second hand.kinematics, `ghost`, reads the same devices with its transmitter 12 cm higher:
// kGhost connects it to the camera's ghost inputs, kDrawnAtGhost makes it the drawn hand
// (physics.ode's hand_proxies) with no ghost. The last frame (t = 0.4 s), as an image.
Image last_frame(Wiring wiring, bool skinned, double alpha) {
  const std::string dir = fresh_dir("ghost");
  std::ofstream(dir + "/scene.yaml")
      << "gravity_m_s2: [0, 0, 0]\n"
         "hands:\n"
         "  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, p_m: [0.3, 0, 0.4]}\n";
  std::ofstream schedule(dir + "/ghost.yaml");
  schedule << "tactus: 1\n"
              "run: {duration: 0.5 s, seed: 1}\n"
              "instances:\n"
              "  - {name: user, impl: user.scripted, rate: 100 Hz, params: {keyframes: [\n"
              "      {at: 0 s, posture: open, wrist: {p_m: [0.3, 0, 0.4], rpy_rad: [0, 0, 0]}},\n"
              "      {at: 1 s}]}}\n"
              "  - {name: glove, impl: glove.sim, rate: 100 Hz, params: {noise_counts: 0}}\n"
              "  - {name: tracker, impl: tracker.sim, rate: 60 Hz,\n"
              "     params: {noise_m: 0, noise_rad: 0}}\n"
              "  - {name: hand, impl: hand.kinematics, rate: 200 Hz,\n"
              "     params: {length_m: 0.19, breadth_m: 0.085}}\n"
              "  - {name: ghost, impl: hand.kinematics, rate: 200 Hz,\n"
              "     params: {length_m: 0.19, breadth_m: 0.085, transmitter_p_m: [0, 0, 0.12]}}\n"
              "  - {name: world, impl: physics.ode, params: {scene: scene.yaml}}\n"
              "  - {name: camera, impl: viz.frames, params: {lighting: false, ghost_alpha: "
           << alpha
           << ",\n"
              "     camera_eye_m: [0.25, -0.8, 0.45], camera_target_m: [0.25, 0, 0.45],\n"
              "     show_time: false, show_vibration: false, show_contacts: false,\n"
              "     show_normals: false"
           << (skinned ? ", hand_skin: " + source_path("models/assets/hand") : "")
           << "}}\n"
              "connections:\n"
              "  - user.hand_rad -> glove.hand_rad\n"
              "  - user.wrist -> tracker.pose1\n";
  for (const char* h : {"hand", "ghost"})
    schedule << "  - glove.angles_rad -> " << h << ".angles_rad\n"
             << "  - glove.sample_time_ns -> " << h << ".glove_time_ns\n"
             << "  - tracker.station1 -> " << h << ".tracker\n";
  schedule << "  - " << (wiring == Wiring::kDrawnAtGhost ? "ghost" : "hand")
           << ".proxies -> world.hand_proxies\n";
  if (wiring == Wiring::kGhost)
    schedule << "  - ghost.proxies -> camera.hand_ghost_proxies\n"
                "  - ghost.links -> camera.hand_ghost_links\n";
  schedule.close();
  System sys =
      frames_system(dir + "/ghost.yaml", {.dir = dir + "/f", .fps = 10, .size_px = {{320, 180}}});
  run_system(sys);
  return read_png(dir + "/f/frame_000004.png");
}

// alpha · hand + (1 − alpha) · background per channel, within 2 (the rasteriser's rounding).
bool blended(const viz::Colour& c, double alpha) {
  const viz::Colour h = viz::SceneStyle{}.hand, b = viz::SceneStyle{}.background;
  const auto near = [&](uint8_t got, uint8_t over, uint8_t under) {
    return std::abs(got - (alpha * over + (1 - alpha) * under)) <= 2;
  };
  return near(c.r, h.r, b.r) && near(c.g, h.g, b.g) && near(c.b, h.b, b.b);
}

void expect_ghost_where_the_hand_would_be(bool skinned) {
  const Image plain = last_frame(Wiring::kNoGhost, skinned, 0.3);
  const Image ghosted = last_frame(Wiring::kGhost, skinned, 0.3);
  const Image there = last_frame(Wiring::kDrawnAtGhost, skinned, 0.3);
  const viz::Colour hand = viz::SceneStyle{}.hand, background = viz::SceneStyle{}.background;
  ASSERT_EQ(ghosted.rgb.size(), plain.rgb.size());
  size_t ghost = 0, wrong = 0, changed_elsewhere = 0, drawn = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      drawn += plain.at(x, y) == hand;
      if (there.at(x, y) != hand) {
        changed_elsewhere += ghosted.at(x, y) != plain.at(x, y);
      } else if (plain.at(x, y) == background) {
        ++ghost;
        wrong += !blended(ghosted.at(x, y), 0.3);
      }
    }
  EXPECT_GT(drawn, 500u);
  EXPECT_GT(ghost, 500u);  // the ghost is 12 cm above the hand: mostly over the background
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(changed_elsewhere, 0u);
}

TEST(VizGhost, AGhostsProxiesAreDrawnTranslucentWhereTheyAreAndNothingElseChanges) {
  expect_ghost_where_the_hand_would_be(false);
}

TEST(VizGhost, WithASkinTheGhostIsTheSkinPosedByItsLinks) {
  expect_ghost_where_the_hand_would_be(true);
}

TEST(VizGhost, GhostAlphaZeroDrawsNoGhost) {
  EXPECT_EQ(last_frame(Wiring::kGhost, false, 0).rgb, last_frame(Wiring::kNoGhost, false, 0).rgb);
}

TEST(VizGhost, GhostAlphaOutsideZeroToOneIsRefused) {
  try {
    last_frame(Wiring::kGhost, false, 1.5);
    FAIL() << "ghost_alpha 1.5 was accepted";
  } catch (const SpecError& e) {
    const std::string want =
        "/ghost/ghost.yaml:15:77: instance 'camera', parameter 'ghost_alpha': expected a number in "
        "[0, 1], got 1.5 \u2014 opacity of a hand's ghost (0: not drawn)";
    EXPECT_TRUE(std::string(e.what()).ends_with(want)) << e.what();
  }
}

}  // namespace
}  // namespace tactus::test
