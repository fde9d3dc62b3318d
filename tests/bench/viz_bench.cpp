// The renderer's frame rate at 1280 × 720 (goal: at least 30 frames per second) for 50 boxes,
// a sphere, the Stanford bunny and the hand on the ground, headless on OSMesa (llvmpipe):
// drawing with every overlay and glFinish, then also writing the PNG. docs/performance.md
// records the numbers.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "tools/app/registry.h"
#include "viz/camera.h"
#include "viz/draw.h"
#include "viz/osmesa_context.h"
#include "viz/overlays.h"
#include "viz/png.h"

namespace {

using namespace tactus;

physics::Scene bench_scene() {
  std::string text =
      "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\n"
      "bodies:\n"
      "  - {name: ball, shape: sphere, radius_m: 0.1, p_m: [-0.6, 0.3, 0.1]}\n"
      "  - {name: bunny, shape: mesh, mesh: ../../models/assets/bunny/bun_zipper_res3.ply,\n"
      "     p_m: [-0.6, -0.3, 0.05], rpy_deg: [90, 0, 0]}\n";
  for (int i = 0; i < 50; ++i)
    text += "  - {name: box" + std::to_string(i) + ", shape: box, size_m: [0.1, 0.1, 0.1], p_m: [" +
            std::to_string(0.12 * (i % 10)) + ", " + std::to_string(0.12 * (i / 10) - 0.3) +
            ", 0.05]}\n";
  text += "hands:\n  - {name: hand, side: right, p_m: [0.5, 0, 0.5]}\n";
  return physics::parse_scene(text, TACTUS_BENCH_DIR "/viz_scene.yaml", app::scene_loaders());
}

struct Setup {
  static constexpr int kWidth = 1280, kHeight = 720;
  physics::Scene scene = bench_scene();
  viz::SceneDrawer drawer{scene, viz::SceneStyle{}};
  viz::Camera camera = viz::default_camera(scene);
  viz::OsMesaContext context{kWidth, kHeight};
  physics::ContactList contacts;
  devices::Amplitudes amplitude{0.2, 0.4, 0.6, 0.8, 1.0, 0.5};
  Setup() {
    for (int i = 0; i < 50; ++i)  // four contacts under each box
      for (int k = 0; k < 4; ++k)
        contacts.contacts.push_back({i + 2,
                                     -1,
                                     -1,
                                     {0.12 * (i % 10) + 0.05 * (k % 2), 0.12 * (i / 10) - 0.3, 0},
                                     {0, 0, 1},
                                     0.001});
  }
  void frame(int64_t k) {
    const viz::GlApi& gl = context.gl();
    drawer.draw(gl, camera, kWidth, kHeight, drawer.initial_states());
    viz::draw_contacts(gl, contacts, true, true, 0.05);
    viz::draw_vibration_bars(gl, amplitude, kWidth, kHeight);
    viz::draw_time_text(gl, Time{k * 33333333}, kWidth, kHeight);
    gl.Finish();
  }
};

void BM_VizFrame(benchmark::State& state) {
  Setup s;
  int64_t k = 0;
  for (auto _ : state) s.frame(k++);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
  state.SetLabel(s.context.version());
}
BENCHMARK(BM_VizFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VizFrameAndPng(benchmark::State& state) {
  Setup s;
  const std::string file =
      (std::filesystem::temp_directory_path() / "tactus_viz_bench.png").string();
  int64_t k = 0;
  for (auto _ : state) {
    s.frame(k++);
    viz::write_png_rgba_bottom_up(file, s.context.read_rgba(), Setup::kWidth, Setup::kHeight);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
  std::filesystem::remove(file);
}
BENCHMARK(BM_VizFrameAndPng)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
