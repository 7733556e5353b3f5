// Cost of the CNN 2D backends on 2 threads (target: <= 60 ms per frame on 2 cores): whole
// detect() per frame (letterbox + OpenCV DNN + decoding + mapping) at Kinect v2 colour resolution
// and at half of it, per tiling mode, on a textured frame; MoveNet's C++ decoding alone; and
// OpenPose's PAF grouping alone on synthetic BODY_25 outputs of 3 people (its network is not
// measured: mvskel does not have OpenPose's model files). bench_cnn_rendered times the same
// backends on a rendered capture, where PersonCrops has people to crop.
// Skips (with a message) when the `make models` cache is absent. "Time" is wall clock, "CPU" the
// whole process's CPU time (both inference threads): on a shared, loaded machine the wall time
// grows with the load while CPU / threads stays close to the wall time of an idle one.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include "cnn_bench_util.hpp"
#include "detector/cnn/movenet_decode.hpp"
#include "detector/cnn/openpose_decode.hpp"
#include "mvskel/core/random.hpp"
#include "openpose_synthetic.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

using test::model_missing;
using test::run_detect;

// A deterministic textured frame (content does not change the network's cost).
cv::Mat textured_frame(cv::Size size) {
  cv::Mat img(size, CV_8UC3);
  core::Rng rng(11);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar((x / 7) % 256), uchar((y / 5) % 256), uchar(rng.below(256)));
  return img;
}

void BM_CnnDetect(benchmark::State& state, CnnModel model, CnnTiling tiling, cv::Size size) {
  if (model_missing(state, model)) return;
  run_detect(state, model, tiling, textured_frame(size));
}

BENCHMARK_CAPTURE(BM_CnnDetect, movenet_full_1920x1080, CnnModel::MoveNetMultiPose, CnnTiling::FullFrame, cv::Size(1920, 1080))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetect, movenet_full_960x540, CnnModel::MoveNetMultiPose, CnnTiling::FullFrame, cv::Size(960, 540))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetect, movenet_tiles2x1_960x540, CnnModel::MoveNetMultiPose, CnnTiling::Tiles2x1, cv::Size(960, 540))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetect, posenet_full_960x540, CnnModel::PoseNet, CnnTiling::FullFrame, cv::Size(960, 540))
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();

// Decoding alone on synthetic heads (every centre a candidate: the worst case for the box scan).
void BM_MoveNetDecode(benchmark::State& state) {
  constexpr int G = 64;
  core::Rng rng(3);
  std::vector<float> centre(G * G), heat(17 * G * G), reg(34 * G * G), off(34 * G * G), box_off(2 * G * G),
      box_scale(2 * G * G);
  for (auto* v : {&centre, &heat})
    for (float& x : *v) x = float(rng.uniform());
  for (auto* v : {&reg, &off, &box_off})
    for (float& x : *v) x = float(rng.uniform(-3, 3));
  for (float& x : box_scale) x = float(rng.uniform(10, 60));
  const MoveNetHeads heads{G, G, centre.data(), heat.data(), reg.data(), off.data(), box_off.data(), box_scale.data()};
  for (auto _ : state) benchmark::DoNotOptimize(decode_movenet(heads, MoveNetDecodeParams{}));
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
    const auto found = decode_openpose(net.view(), OpenPoseModel::Body25, s);
    people = found.size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["people"] = double(people);
  state.counters["threads"] = cv::getNumThreads();
}
BENCHMARK(BM_OpenPoseDecode)->ArgName("upsample")->Arg(8)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace mvskel::tracker::detector::cnn

BENCHMARK_MAIN();
