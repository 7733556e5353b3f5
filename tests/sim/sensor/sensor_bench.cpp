// Sensor model and registration speed (targets: <= 1 ms per 512x424 depth frame on one
// core; registration a few ms). Prints ms per frame; not a timed test.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "analytic_views.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/sensor/registration.hpp"
#include "mvskel/sim/sensor/sensor_model.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"

namespace {

using namespace mvskel;
using namespace mvskel::sim;

const char* const kPresets[] = {"ideal", "kinect_v2", "kinect_v2_harsh"};

void BM_MeasureDepth(benchmark::State& state) {
  const char* preset = kPresets[state.range(0)];
  const core::KinectCalibration k = core::kinect_v2_preset();
  const render::DepthView view = sensor::testing::room_view(k.depth);
  const sensor::SensorModel model(*sensor::sensor_preset(preset), k.depth);
  cv::Mat out;
  std::uint64_t frame = 0;
  for (auto _ : state) {
    model.measure_depth(view, {1, 0, frame++}, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel(std::string(preset) + " 512x424");
  state.counters["ms_per_frame"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MeasureDepth)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// One effect at a time on top of `ideal`, to see where the time goes.
void BM_MeasureDepthOneEffect(benchmark::State& state) {
  sensor::SensorModelParams p = *sensor::sensor_preset("ideal");
  auto& d = p.depth;
  const char* names[] = {"axial", "lateral", "flying", "grazing+dark", "quantise+clip", "holes+clusters"};
  switch (state.range(0)) {
    case 0: d.axial = true; break;
    case 1: d.lateral = true; break;
    case 2: d.flying_pixels = true; break;
    case 3: d.grazing_dropout = d.dark_dropout = true; break;
    case 4: d.quantise_mm = d.range_clip = true; break;
    default: d.random_holes = d.clustered_holes = true; break;
  }
  const core::KinectCalibration k = core::kinect_v2_preset();
  const render::DepthView view = sensor::testing::room_view(k.depth);
  const sensor::SensorModel model(p, k.depth);
  cv::Mat out;
  std::uint64_t frame = 0;
  for (auto _ : state) {
    model.measure_depth(view, {1, 0, frame++}, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel(std::string("ideal + ") + names[state.range(0)]);
  state.counters["ms_per_frame"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MeasureDepthOneEffect)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

// A plain copy of the frame: the memory floor of any per-pixel pass on this machine.
void BM_CopyDepthFrame(benchmark::State& state) {
  const core::KinectCalibration k = core::kinect_v2_preset();
  const render::DepthView view = sensor::testing::room_view(k.depth);
  cv::Mat out;
  for (auto _ : state) {
    view.depth_m.copyTo(out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel("reference: cv::Mat::copyTo of 512x424 float");
  state.counters["ms_per_frame"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CopyDepthFrame)->Unit(benchmark::kMillisecond);

void BM_ColourNoise(benchmark::State& state) {
  const bool full = state.range(0) == 1;
  const core::KinectCalibration k =
      core::kinect_v2_preset(full ? core::ColourResolution::Full1080p : core::ColourResolution::QHD540p);
  cv::Mat bgr(k.colour.height_px, k.colour.width_px, CV_8UC3);
  cv::randu(bgr, 0, 255);
  const sensor::SensorModel model(*sensor::sensor_preset("kinect_v2"), k.depth);
  cv::Mat out;
  std::uint64_t frame = 0;
  for (auto _ : state) {
    model.add_colour_noise(bgr, {1, 0, frame++}, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel(full ? "kinect_v2 1920x1080" : "kinect_v2 QHD 960x540");
  state.counters["ms_per_frame"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ColourNoise)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

void BM_Registration(benchmark::State& state) {
  const bool full = state.range(0) == 1;
  const core::KinectCalibration k =
      core::kinect_v2_preset(full ? core::ColourResolution::Full1080p : core::ColourResolution::QHD540p);
  const sensor::SensorModel model(*sensor::sensor_preset("kinect_v2"), k.depth);
  const cv::Mat depth = model.measure_depth(sensor::testing::room_view(k.depth), {1, 0, 0});
  const sensor::Registration reg(k);
  cv::Mat out;
  for (auto _ : state) {
    reg.apply(depth, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel(full ? "512x424 -> 1920x1080" : "512x424 -> QHD 960x540");
  state.counters["ms_per_frame"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Registration)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

void BM_RegistrationSetup(benchmark::State& state) {
  const core::KinectCalibration k = core::kinect_v2_preset();
  for (auto _ : state) {
    const sensor::Registration reg(k);
    benchmark::DoNotOptimize(&reg);
  }
  state.SetLabel("lookup tables for one camera (once per camera)");
}
BENCHMARK(BM_RegistrationSetup)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
