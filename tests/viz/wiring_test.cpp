// How --frames adds the renderer to a schedule, and the renderer's building blocks: camera,
// colours, tessellation, the OSMesa loader's message.
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "tests/support/run_helpers.h"
#include "tests/support/viz_support.h"
#include "tools/app/registry.h"
#include "viz/camera.h"
#include "viz/draw.h"
#include "viz/osmesa_context.h"
#include "viz/wiring.h"

namespace tactus::test {
namespace {

bool has_connection(const Schedule& s, const std::string& from, const std::string& to) {
  return std::any_of(s.connections.begin(), s.connections.end(), [&](const ConnectionSpec& c) {
    return c.from.str() == from && c.to.str() == to;
  });
}

TEST(VizWiring, ConnectsHandProxiesLinksContactsAndAmplitude) {
  Schedule s = load_schedule(source_path("schedules/hand.yaml"));
  const size_t before = s.connections.size();
  viz::add_frames(s, {.dir = fresh_dir("out"), .fps = 25, .size_px = {{640, 360}}},
                  app::scene_loaders());
  const InstanceSpec& viz = s.instances.back();
  EXPECT_EQ(viz.name, "viz");
  EXPECT_EQ(viz.impl, "viz.frames");
  EXPECT_EQ(viz.params["scene"].Scalar(), "scenes/hand_touch.yaml");
  EXPECT_EQ(viz.params["physics"].Scalar(), "world");
  EXPECT_EQ(viz.params["fps"].as<int>(), 25);
  EXPECT_EQ(viz.params["width"].as<int>(), 640);
  EXPECT_EQ(s.connections.size(), before + 4);  // the scene has no moving body but the hand
  EXPECT_TRUE(has_connection(s, "hand.proxies", "viz.hand_proxies"));
  EXPECT_TRUE(has_connection(s, "hand.links", "viz.hand_links"));
  EXPECT_TRUE(has_connection(s, "world.contacts", "viz.contacts"));
  EXPECT_TRUE(has_connection(s, "haptics.amplitude", "viz.amplitude"));
  const System sys = elaborate(std::move(s), test_registry());
  EXPECT_EQ(sys.instances.back().rate, Rate(25));
}

// grasp.yaml: its classifier's objects (every dynamic body) go to <object>_grasp.
TEST(VizWiring, ConnectsTheClassifiersObjects) {
  Schedule s = load_schedule(source_path("schedules/grasp.yaml"));
  viz::add_frames(s, {.dir = fresh_dir("out")}, app::scene_loaders());
  EXPECT_TRUE(has_connection(s, "grasp.cube", "camera.cube_grasp"));
  EXPECT_TRUE(has_connection(s, "grasp.ball", "camera.ball_grasp"));
  EXPECT_NO_THROW(elaborate(std::move(s), test_registry()));
}

TEST(VizWiring, ConnectsEveryMovingBody) {
  Schedule s = load_schedule(source_path("schedules/physics.yaml"));
  viz::add_frames(s, {.dir = fresh_dir("out")}, app::scene_loaders());
  EXPECT_EQ(s.connections.size(), 3u + 55u + 1u);  // drop, bunny, ball, the wall, contacts
  EXPECT_TRUE(has_connection(s, "world.bunny", "viz.bunny"));
  EXPECT_TRUE(has_connection(s, "world.b9_2", "viz.b9_2"));
  const System sys = elaborate(std::move(s), test_registry());
  EXPECT_EQ(sys.instances.back().rate, Rate(30));
}

TEST(VizWiring, ConfiguresTheSchedulesOwnRendererAndKeepsItsConnections) {
  const std::string dir = fresh_dir("sched");
  std::ofstream(dir + "/s.yaml") << "tactus: 1\nrun: {duration: 1 s}\ninstances:\n"
                                    "  - {name: world, impl: physics.ode,\n"
                                    "     params: {scene: "
                                 << source_path("schedules/scenes/drop_wall.yaml")
                                 << "}}\n"
                                    "  - {name: cam, impl: viz.frames, params: {fps: 12}}\n"
                                    "connections:\n  - world.ball -> cam.ball\n";
  Schedule s = load_schedule(dir + "/s.yaml");
  viz::add_frames(s, {.dir = dir + "/frames"}, app::scene_loaders());
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.instances[1].params["fps"].as<int>(), 12);
  EXPECT_EQ(s.instances[1].params["dir"].Scalar(), dir + "/frames");
  EXPECT_EQ(std::count_if(s.connections.begin(), s.connections.end(),
                          [](const ConnectionSpec& c) { return c.to.str() == "cam.ball"; }),
            1);
  EXPECT_NO_THROW(elaborate(std::move(s), test_registry()));
}

std::string add_frames_error(const std::string& schedule, const std::string& dir) {
  Schedule s = load_schedule(source_path(schedule));
  try {
    viz::add_frames(s, {.dir = dir}, app::scene_loaders());
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(VizWiring, PinnedMessages) {
  EXPECT_EQ(
      add_frames_error("schedules/demo.yaml", fresh_dir("out")),
      "--frames: " + source_path("schedules/demo.yaml") + " has no physics.ode instance to draw");
  EXPECT_EQ(add_frames_error("schedules/physics.yaml", "/proc/nope"),
            "--frames /proc/nope: cannot create the frame directory /proc/nope: No such file or "
            "directory");
  EXPECT_THROW(viz::parse_size("1280"), SpecError);
  EXPECT_THROW(viz::parse_size("12x0"), SpecError);
  EXPECT_EQ(viz::parse_size("1280x720"), (std::array<int64_t, 2>{1280, 720}));
}

TEST(VizCamera, TheTargetProjectsToTheImageCentreAndPointsBehindToNothing) {
  viz::Camera c;
  c.eye_m = {1, -2, 3};
  c.target_m = {0.2, 0.1, 0.4};
  const auto p = viz::project(c, 640, 480, c.target_m);
  ASSERT_TRUE(p);
  EXPECT_NEAR((*p)[0], 320, 1e-9);
  EXPECT_NEAR((*p)[1], 240, 1e-9);
  EXPECT_FALSE(viz::project(c, 640, 480, {2, -4, 5.6}));
  // Up in the world is up in the image (rows count down).
  const auto above = viz::project(c, 640, 480, {0.2, 0.1, 0.5});
  ASSERT_TRUE(above);
  EXPECT_LT((*above)[1], 240);
}

TEST(VizCamera, DefaultLooksAtTheMovingBodies) {
  const auto scene =
      physics::load_scene(source_path("schedules/scenes/hand_touch.yaml"), app::scene_loaders());
  const viz::Camera c = viz::default_camera(scene);
  // The hand's bodies, hanging below its wrist at (0.30, 0.10, 0.45); the static block at
  // (0.40, 0, 0.05) does not count.
  EXPECT_NEAR(c.target_m[0], 0.3, 0.05);
  EXPECT_NEAR(c.target_m[2], 0.35, 0.05);
  EXPECT_GT(c.eye_m[2], c.target_m[2]);
}

TEST(VizColours, FromTheNameAloneAndStable) {
  EXPECT_EQ(viz::colour_from_name("ball"), viz::colour_from_name("ball"));
  EXPECT_NE(viz::colour_from_name("ball"), viz::colour_from_name("bunny"));
  const viz::Colour c = viz::colour_from_name("ball");
  EXPECT_EQ(std::max({c.r, c.g, c.b}), 217);  // HSV value 0.85
}

TEST(VizTessellation, ShapesGiveClosedTrianglesWithUnitNormals) {
  physics::Shape box;
  box.kind = physics::Shape::kBox;
  box.size_m = {1, 2, 3};
  EXPECT_EQ(viz::tessellate(box).vertices(), 36);
  physics::Shape capsule;
  capsule.kind = physics::Shape::kCapsule;
  capsule.radius_m = 0.1;
  capsule.length_m = 0.3;
  const viz::DrawMesh m = viz::tessellate(capsule);
  ASSERT_GT(m.vertices(), 0);
  float top = -1;
  for (int i = 0; i < m.vertices(); ++i) {
    const float* n = &m.normals[static_cast<size_t>(3 * i)];
    EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1, 1e-6);
    top = std::max(top, m.xyz_m[static_cast<size_t>(3 * i + 2)]);
  }
  EXPECT_NEAR(top, 0.25, 1e-6);  // half the length plus the radius
}

TEST(VizOsMesa, AMissingLibraryIsAClearError) {
  try {
    viz::OsMesaContext c(64, 36, "libOSMesa-not-here.so");
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot load OSMesa (libOSMesa-not-here.so): ", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("apt-get install libosmesa6"), std::string::npos);
  }
}

TEST(VizOsMesa, GivesACompatibilityContext) {
  viz::OsMesaContext c(64, 36);
  EXPECT_NE(c.version().find("Mesa"), std::string::npos) << c.version();
}

}  // namespace
}  // namespace tactus::test
