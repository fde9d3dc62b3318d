// The EGL surfaceless back-end: what it draws (against the camera's projection and against the
// OSMesa back-end on the same scene), that contexts can live side by side, and its errors.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "tests/support/run_helpers.h"
#include "tools/app/registry.h"
#include "viz/camera.h"
#include "viz/draw.h"
#include "viz/egl_context.h"
#include "viz/osmesa_context.h"
#include "viz/overlays.h"

namespace tactus::test {
namespace {

// The pixel at (column, row from the top) of a read_rgba() frame (bottom row first).
viz::Colour pixel(const viz::RenderContext& c, const uint8_t* rgba, int column, int row) {
  const size_t i =
      (static_cast<size_t>(c.height_px() - 1 - row) * static_cast<size_t>(c.width_px()) + column) *
      4;
  return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

// A red box and a sphere in front of a fixed camera, as in frames_test.cpp.
physics::Scene box_scene() {
  return physics::parse_scene(
      "bodies:\n"
      "  - {name: box, shape: box, size_m: [0.4, 0.4, 0.4], p_m: [0, 0, 0.5]}\n"
      "  - {name: ball, shape: sphere, radius_m: 0.2, p_m: [1, 0, 0.5]}\n",
      source_path("egl_box_scene.yaml"), app::scene_loaders());
}

viz::Camera box_camera() {
  viz::Camera c;
  c.eye_m = {0.5, -3, 0.5};
  c.target_m = {0.5, 0, 0.5};
  return c;
}

// The benchmark's kind of scene, lit: ground, sphere, bunny, boxes and the hand, with every
// overlay (points, lines, the vibration bars and the time text).
physics::Scene busy_scene() {
  std::string text =
      "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\n"
      "bodies:\n"
      "  - {name: ball, shape: sphere, radius_m: 0.1, p_m: [-0.6, 0.3, 0.1]}\n"
      "  - {name: bunny, shape: mesh, mesh: models/assets/bunny/bun_zipper_res3.ply,\n"
      "     p_m: [-0.6, -0.3, 0.05], rpy_deg: [90, 0, 0]}\n";
  for (int i = 0; i < 12; ++i)
    text += "  - {name: box" + std::to_string(i) + ", shape: box, size_m: [0.1, 0.1, 0.1], p_m: [" +
            std::to_string(0.12 * (i % 4)) + ", " + std::to_string(0.12 * (i / 4) - 0.3) +
            ", 0.05]}\n";
  text += "hands:\n  - {name: hand, side: right, p_m: [0.5, 0, 0.5]}\n";
  return physics::parse_scene(text, source_path("egl_busy_scene.yaml"), app::scene_loaders());
}

std::vector<uint8_t> draw_busy(viz::RenderContext& c) {
  const physics::Scene scene = busy_scene();
  const viz::SceneDrawer drawer(scene, viz::SceneStyle{});
  physics::ContactList contacts;
  for (int i = 0; i < 12; ++i)
    contacts.contacts.push_back(
        {i + 2, -1, -1, {0.12 * (i % 4), 0.12 * (i / 4) - 0.3, 0}, {0, 0, 1}, 0.001});
  c.make_current();
  const viz::GlApi& gl = c.gl();
  drawer.draw(gl, viz::default_camera(scene), c.width_px(), c.height_px(), drawer.initial_states());
  viz::draw_contacts(gl, contacts, true, true, 0.05);
  viz::draw_vibration_bars(gl, {0.2, 0.4, 0.6, 0.8, 1.0, 0.5}, c.width_px(), c.height_px());
  viz::draw_time_text(gl, Time{Duration::millis(1234).ns}, c.width_px(), c.height_px());
  const uint8_t* rgba = c.read_rgba();
  return {rgba, rgba + static_cast<size_t>(c.width_px()) * c.height_px() * 4};
}

TEST(EglContext, ABodysProjectedCentreHasItsColourAndTheBackgroundIsElsewhere) {
  const physics::Scene scene = box_scene();
  viz::SceneStyle style;
  style.lighting = false;
  style.colours["box"] = {255, 0, 0};
  const viz::SceneDrawer drawer(scene, style);
  viz::EglContext c(320, 180);
  ASSERT_EQ(c.width_px(), 320);
  ASSERT_EQ(c.height_px(), 180);
  drawer.draw(c.gl(), box_camera(), 320, 180, drawer.initial_states());
  const uint8_t* rgba = c.read_rgba();
  const auto box = viz::project(box_camera(), 320, 180, {0, 0, 0.5});
  const auto ball = viz::project(box_camera(), 320, 180, {1, 0, 0.5});
  ASSERT_TRUE(box && ball);
  EXPECT_EQ(pixel(c, rgba, int((*box)[0]), int((*box)[1])), (viz::Colour{255, 0, 0}));
  EXPECT_EQ(pixel(c, rgba, int((*ball)[0]), int((*ball)[1])), viz::colour_from_name("ball"));
  const viz::Colour background = style.background;
  EXPECT_EQ(pixel(c, rgba, 2, 2), background);     // top left: tells the row order too
  EXPECT_EQ(pixel(c, rgba, 160, 20), background);  // above both bodies
  EXPECT_EQ(pixel(c, rgba, 317, 177), background);
  EXPECT_EQ(rgba[3], 255);  // opaque
}

// Both back-ends run Mesa's llvmpipe on the same calls: the frames are the same bytes.
TEST(EglContext, DrawsTheSamePixelsAsOsMesa) {
  viz::OsMesaContext osmesa(400, 240);
  const std::vector<uint8_t> reference = draw_busy(osmesa);
  viz::EglContext egl(400, 240);
  const std::vector<uint8_t> frame = draw_busy(egl);
  ASSERT_EQ(frame.size(), reference.size());
  size_t differing = 0;
  for (size_t i = 0; i < frame.size(); ++i) differing += frame[i] != reference[i];
  EXPECT_EQ(differing, 0u) << "of " << frame.size() << " bytes";
  // The reference is a picture: most of it is ground and bodies, not the background.
  const viz::Colour background = viz::SceneStyle{}.background;
  size_t drawn = 0;
  for (int row = 0; row < 240; ++row)
    for (int column = 0; column < 400; ++column)
      drawn += pixel(osmesa, reference.data(), column, row) != background;
  EXPECT_GT(drawn, 400u * 240u / 2);
}

// All contexts share one EGL display: destroying one must leave the others working.
TEST(EglContext, AContextOutlivesAnotherOneDestroyed) {
  viz::EglContext first(16, 8);
  { viz::EglContext second(8, 4); }
  first.make_current();
  first.gl().ClearColor(0, 1, 0, 1);
  first.gl().Clear(GL_COLOR_BUFFER_BIT);
  const uint8_t* rgba = first.read_rgba();
  EXPECT_EQ(pixel(first, rgba, 15, 7), (viz::Colour{0, 255, 0}));
  EXPECT_EQ(pixel(first, rgba, 0, 0), (viz::Colour{0, 255, 0}));
}

TEST(EglContext, GivesAMesaCompatibilityContext) {
  viz::EglContext c(64, 36);
  EXPECT_THAT(c.version(), testing::HasSubstr("Compatibility Profile"));
  EXPECT_THAT(c.version(), testing::HasSubstr("Mesa"));
}

TEST(EglContext, AMissingLibraryIsAClearError) {
  try {
    viz::EglContext c(64, 36, "libEGL-not-here.so.1");
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("cannot load EGL (libEGL-not-here.so.1): ", 0), 0u) << what;
    EXPECT_THAT(what, testing::EndsWith("; headless EGL frames need Debian's libegl1 and "
                                        "libegl-mesa0 (apt-get install libegl1 libegl-mesa0)"));
  }
}

TEST(EglContext, AFrameSizeOutsideTheLimitsIsAClearError) {
  EXPECT_THROW(viz::EglContext(0, 36), RunError);
  EXPECT_THROW(viz::EglContext(64, 16385), RunError);
}

// libEGL.so.1 without Mesa's driver: glvnd finds no vendor when pointed at a file that does not
// exist. In a fresh process (the death test re-runs the binary), since glvnd reads it once.
TEST(EglContext, AMissingDriverIsAClearError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
        try {
          viz::EglContext c(64, 36);
        } catch (const RunError& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::exit(7);
        }
        std::exit(0);
      },
      testing::ExitedWithCode(7),
      "EGL: libEGL.so.1 offers no surfaceless platform \\(EGL_MESA_platform_surfaceless\\); it "
      "comes with Mesa's EGL driver \\(apt-get install libegl-mesa0\\)");
}

}  // namespace
}  // namespace tactus::test
