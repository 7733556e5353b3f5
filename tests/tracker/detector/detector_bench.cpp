// Per-frame cost of the single-view detector's parts: lifting 5 people (target < 0.2 ms per
// frame), the simulated 2D backend, and both together, at the Kinect's qHD (960x540,
// the default) and full HD colour resolutions.
#include <benchmark/benchmark.h>

#include "mvskel/tracker/detector/detector.hpp"
#include "mvskel/tracker/detector/lifter.hpp"
#include "mvskel/tracker/detector/simulated_backend.hpp"
#include "raycast_scene.hpp"

namespace {

using namespace mvskel;

struct World {
  tracker::detector::test::RaycastScene scene;
  core::RgbdFrame frame;
  core::FrameTruth truth;
};

// Five people side by side in front of the wall, as in the default scene's crowd.
const World& five_people(int height_px) {
  static World qhd, fhd;
  World& w = height_px == 1080 ? fhd : qhd;
  if (w.frame.colour_bgr.empty()) {
    w.scene.camera = tracker::detector::test::qhd_camera(true);
    if (height_px == 1080) {
      core::PinholeCamera& c = w.scene.camera;
      c.width_px = 1920, c.height_px = 1080, c.fx_px = c.fy_px = 1081.37, c.cx_px = 959.5, c.cy_px = 539.5;
    }
    w.scene.wall_z_m = 4.5;
    for (int i = 0; i < 5; ++i) w.scene.add_person(i, -1.3 + 0.65 * i, 3.2 + 0.15 * (i % 2));
    w.frame.camera_index = 0;
    w.scene.render(w.frame, w.truth);
  }
  return w;
}

void BM_Lift5People(benchmark::State& state) {
  const World& w = five_people(static_cast<int>(state.range(0)));
  tracker::detector::TruthSlot backend_truth;
  tracker::detector::SimulatedBackend backend(
      *tracker::detector::simulated_backend_preset(state.range(1) ? "openpose_like" : "perfect"), 1,
      backend_truth.source());
  const auto skeletons = tracker::detector::test::detect(backend, backend_truth, w.frame, w.truth);
  const tracker::detector::Lifter lifter(w.scene.camera, tracker::detector::LifterSettings{});
  for (auto _ : state) {
    auto lifted = lifter.lift_all(skeletons, w.frame.registered_depth_m);
    benchmark::DoNotOptimize(lifted.data());
  }
  state.counters["people"] = static_cast<double>(skeletons.size());
  state.counters["window_px"] = lifter.window_pixels();
  state.SetLabel(state.range(1) ? "openpose_like 2D" : "perfect 2D");
}
BENCHMARK(BM_Lift5People)->Args({540, 0})->Args({540, 1})->Args({1080, 0})->Args({1080, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_SimulatedBackend5People(benchmark::State& state) {
  World w = five_people(static_cast<int>(state.range(0)));
  const char* presets[] = {"perfect", "openpose_like", "harsh"};
  tracker::detector::TruthSlot backend_truth;
  tracker::detector::SimulatedBackend backend(*tracker::detector::simulated_backend_preset(presets[state.range(1)]), 1,
                                              backend_truth.source());
  std::uint64_t frame = 0;
  for (auto _ : state) {
    w.frame.frame_index = w.truth.frame_index = frame++;  // fresh random draws each frame
    auto out = tracker::detector::test::detect(backend, backend_truth, w.frame, w.truth);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(presets[state.range(1)]);
}
BENCHMARK(BM_SimulatedBackend5People)->Args({540, 0})->Args({540, 1})->Args({540, 2})->Args({1080, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_Detector5People(benchmark::State& state) {
  World w = five_people(static_cast<int>(state.range(0)));
  tracker::detector::TruthSlot detector_truth;
  tracker::detector::Detector detector = tracker::detector::make_simulated_detector(
      tracker::detector::DetectorSettings{}, w.scene.camera, 1, detector_truth.source());
  std::uint64_t frame = 0;
  for (auto _ : state) {
    w.frame.frame_index = w.truth.frame_index = frame++;
    auto d = tracker::detector::test::detect(detector, detector_truth, w.frame, w.truth);
    benchmark::DoNotOptimize(d.skeletons.data());
  }
  state.SetLabel("openpose_like + lifting");
}
BENCHMARK(BM_Detector5People)->Arg(540)->Arg(1080)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
