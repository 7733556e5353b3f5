// Cost of the CNN 2D backends on 2 threads on a rendered capture of scenes/default.yaml (two people
// in view, so PersonCrops has people to crop), per model and tiling mode; bench_cnn times them on
// synthetic frames and their decoders alone. Skips (with a message) when the `make models` cache is
// absent. "Time" is wall clock, "CPU" the whole process's CPU time (both inference threads).
#include <benchmark/benchmark.h>

#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"
#include "tracker/cnn/cnn_bench_util.hpp"

namespace mvskel::pipeline {
namespace {

namespace cnn = tracker::detector::cnn;
using cnn::test::model_missing;
using cnn::test::run_detect;

// The first capture of scenes/default.yaml's first camera (QHD, two people in view), rendered once.
const cv::Mat& rendered_frame() {
  static const cv::Mat frame = [] {
    sim::scene::Scene scene = sim::scene::load_scene(MVSKEL_SOURCE_DIR "/scenes/default.yaml");
    sim::SimulatorOptions options;
    options.max_frames_per_camera = 1;
    sim::Simulator simulator(scene, options);
    sim::SimulatedCapture c;
    simulator.next(c);
    return c.frame.colour_bgr.clone();
  }();
  return frame;
}

void BM_CnnDetectRendered(benchmark::State& state, cnn::CnnModel model, cnn::CnnTiling tiling) {
  if (model_missing(state, model)) return;
  run_detect(state, model, tiling, rendered_frame());
}

BENCHMARK_CAPTURE(BM_CnnDetectRendered, movenet_full_rendered, cnn::CnnModel::MoveNetMultiPose,
                  cnn::CnnTiling::FullFrame)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetectRendered, movenet_tiles2x1_rendered, cnn::CnnModel::MoveNetMultiPose,
                  cnn::CnnTiling::Tiles2x1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetectRendered, movenet_person_crops_rendered, cnn::CnnModel::MoveNetMultiPose,
                  cnn::CnnTiling::PersonCrops)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CnnDetectRendered, posenet_full_rendered, cnn::CnnModel::PoseNet, cnn::CnnTiling::FullFrame)
    ->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace mvskel::pipeline

BENCHMARK_MAIN();
