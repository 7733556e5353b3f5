#pragma once
// What the CNN benchmarks share: skip without the `make models` cache, and time detect() on one
// frame at 2 inference threads.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"

namespace mvskel::tracker::detector::cnn::test {

inline bool model_missing(benchmark::State& state, CnnModel model) {
  const std::string path = default_model_path(model);
  if (std::filesystem::is_regular_file(path)) return false;
  state.SkipWithError(("model " + path + " absent: run `make models`").c_str());
  return true;
}

inline void run_detect(benchmark::State& state, CnnModel model, CnnTiling tiling, const cv::Mat& colour) {
  CnnSettings s;
  s.model = model;
  s.tiling = tiling;
  s.num_threads = 2;
  auto backend = make_cnn_backend(s);
  core::RgbdFrame frame;
  frame.colour_bgr = colour;
  std::size_t people = backend->detect(frame).size();  // warm-up: first inference allocates
  for (auto _ : state) benchmark::DoNotOptimize(backend->detect(frame));
  state.counters["threads"] = cv::getNumThreads();
  state.counters["people"] = double(people);
}

}  // namespace mvskel::tracker::detector::cnn::test
