// Cost of the CNN 2D backends on 2 threads (issue 5 target: <= 60 ms per frame on 2 cores):
// whole detect() per frame (letterbox + OpenCV DNN + decoding + mapping) at Kinect v2 colour
// resolution and at half of it, per tiling mode (on a textured frame, and on a rendered capture
// of scenes/default.yaml where PersonCrops has people to crop); MoveNet's C++ decoding alone; and
// OpenPose's PAF grouping alone on synthetic BODY_25 outputs of 3 people (its network is not
// measured: mvskel does not have OpenPose's model files).
// Skips (with a message) when the `make models` cache is absent. "Time" is wall clock, "CPU" the
// whole process's CPU time (both inference threads): on a shared, loaded machine the wall time
// grows with the load while CPU / threads stays close to the wall time of an idle one.
#include <benchmark/benchmark.h>

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include "../cnn/openpose_synthetic.hpp"
#include "detector/cnn/movenet_decode.hpp"
#include "detector/cnn/openpose_decode.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/sim/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"
#include "mvskel/tracker/cnn_backend.hpp"

namespace mvskel {
namespace {

// A deterministic textured frame (content does not change the network's cost).
cv::Mat textured_frame(cv::Size size) {
  cv::Mat img(size, CV_8UC3);
  Rng rng(11);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar((x / 7) % 256), uchar((y / 5) % 256), uchar(rng.below(256)));
  return img;
}

bool model_missing(benchmark::State& state, CnnModel model) {
  const std::string path = default_model_path(model);
  if (std::filesystem::is_regular_file(path)) return false;
  state.SkipWithError(("model " + path + " absent: run `make models`").c_str());
  return true;
}

void run_detect(benchmark::State& state, CnnModel model, CnnTiling tiling, const cv::Mat& colour) {
  CnnSettings s;
  s.model = model;
  s.tiling = tiling;
  s.num_threads = 2;
  auto backend = make_cnn_backend(s);
  RgbdFrame frame;
  frame.colour_bgr = colour;
  std::size_t people = backend->detect(frame, nullptr).size();  // warm-up: first inference allocates
  for (auto _ : state) benchmark::DoNotOptimize(backend->detect(frame, nullptr));
  state.counters["threads"] = cv::getNumThreads();
  state.counters["people"] = double(people);
}

void BM_CnnDetect(benchmark::State& state, CnnModel model, CnnTiling tiling, cv::Size size) {
  if (model_missing(state, model)) return;
  run_detect(state, model, tiling, textured_frame(size));
}

// The first capture of scenes/default.yaml's first camera (QHD, two people in view), rendered once.
const cv::Mat& rendered_frame() {
  static const cv::Mat frame = [] {
    sim::Scene scene = sim::load_scene(MVSKEL_SOURCE_DIR "/scenes/default.yaml");
    sim::SimulatorOptions options;
    options.max_frames_per_camera = 1;
    sim::Simulator simulator(scene, options);
    sim::SimulatedCapture c;
    simulator.next(c);
    return c.frame.colour_bgr.clone();
  }();
  return frame;
}

void BM_CnnDetectRendered(benchmark::State& state, CnnModel model, CnnTiling tiling) {
  if (model_missing(state, model)) return;
  run_detect(state, model, tiling, rendered_frame());
}

BENCHMARK_CAPTURE(BM_CnnDetect, movenet_full_1920x1080, CnnModel::MoveNetMultiPose, CnnTiling::FullFrame, cv::Size(1920, 1080))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetect, movenet_full_960x540, CnnModel::MoveNetMultiPose, CnnTiling::FullFrame, cv::Size(960, 540))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetect, movenet_tiles2x1_960x540, CnnModel::MoveNetMultiPose, CnnTiling::Tiles2x1, cv::Size(960, 540))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetect, posenet_full_960x540, CnnModel::PoseNet, CnnTiling::FullFrame, cv::Size(960, 540))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetectRendered, movenet_full_rendered, CnnModel::MoveNetMultiPose, CnnTiling::FullFrame)
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetectRendered, movenet_tiles2x1_rendered, CnnModel::MoveNetMultiPose, CnnTiling::Tiles2x1)
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetectRendered, movenet_person_crops_rendered, CnnModel::MoveNetMultiPose, CnnTiling::PersonCrops)
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetectRendered, posenet_full_rendered, CnnModel::PoseNet, CnnTiling::FullFrame)
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();

// Decoding alone on synthetic heads (every centre a candidate: the worst case for the box scan).
void BM_MoveNetDecode(benchmark::State& state) {
  constexpr int G = 64;
  Rng rng(3);
  std::vector<float> centre(G * G), heat(17 * G * G), reg(34 * G * G), off(34 * G * G), box_off(2 * G * G),
      box_scale(2 * G * G);
  for (auto* v : {&centre, &heat})
    for (float& x : *v) x = float(rng.uniform());
  for (auto* v : {&reg, &off, &box_off})
    for (float& x : *v) x = float(rng.uniform(-3, 3));
  for (float& x : box_scale) x = float(rng.uniform(10, 60));
  const cnn::MoveNetHeads heads{G, G, centre.data(), heat.data(), reg.data(), off.data(), box_off.data(), box_scale.data()};
  for (auto _ : state) benchmark::DoNotOptimize(cnn::decode_movenet(heads, cnn::MoveNetDecodeParams{}));
}
BENCHMARK(BM_MoveNetDecode)->Unit(benchmark::kMillisecond);

// OpenPose's grouping on BODY_25 outputs at the default 656x368 input (82x46 cells, 78 channels):
// three standing people, upsampling by 8 (OpenPose's) or not at all. The network itself would
// come on top of this (not measurable here: no model file).
void BM_OpenPoseDecode(benchmark::State& state) {
  test::SyntheticOpenPose net;
  net.make(OpenPoseModel::Body25, {test::standing_body25(150, 30, 300), test::standing_body25(330, 40, 280),
                                   test::standing_body25(510, 35, 290)});
  OpenPoseSettings s;
  s.upsample = int(state.range(0));
  std::size_t people = 0;
  for (auto _ : state) {
    const auto found = cnn::decode_openpose(net.view(), OpenPoseModel::Body25, s);
    people = found.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["people"] = double(people);
  state.counters["threads"] = cv::getNumThreads();
}
BENCHMARK(BM_OpenPoseDecode)->ArgName("upsample")->Arg(8)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace mvskel

BENCHMARK_MAIN();
