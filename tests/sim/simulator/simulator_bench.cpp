// Real-time factor of the simulator on the default scene (scenes/default.yaml: four Kinect v2,
// two people, QHD colour): the full capture as the benchmark pipeline consumes it, i.e. posing
// both people at the depth and the colour stamp, depth+labels and colour rendering, the Kinect v2
// sensor model, depth->colour registration and ground truth.
//
// Counters (rates over real time, since llvmpipe renders in its own threads):
//   captures_per_s   captures delivered per second (4 Kinects at 30 Hz in real time need 120)
//   scene_s_per_s    seconds of scene time advanced per second: the real-time factor (>= 1 is
//                    real time)
// Each iteration pulls 30 captures (about 0.25 s of scene); CPU time is the process's (llvmpipe's
// workers included, but not the renderer processes'), so CPU / 30 is the cost of one capture on a
// free core only for rows without renderer processes. The arguments are SimulatorOptions::threads
// (1: the caller's thread; 2: two workers, each with its own GL context) and whether the workers'
// renderers run in processes of their own (0: never, 1: always; renderer_process.hpp): compare the
// rows' captures_per_s within one run (the machine's load moves them all). The simulator is built
// once and warmed up by one capture, outside the timing (loading clips, creating the GL context
// and compiling shaders are start-up, not per-capture cost).
#include <memory>

#include <benchmark/benchmark.h>

#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"

namespace mvskel::sim::simulator {
namespace {

constexpr int kCapturesPerIteration = 30;

void BM_SimulatorDefaultScene(benchmark::State& state) {
  const scene::Scene scene = scene::load_scene(std::filesystem::path(MVSKEL_SOURCE_DIR) / "scenes" / "default.yaml");
  SimulatorOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.renderer_processes = state.range(1) != 0 ? RendererProcesses::Always : RendererProcesses::Never;
  auto simulator = std::make_unique<Simulator>(scene, options);
  SimulatedCapture capture;
  simulator->next(capture);  // untimed warm-up: the first draw compiles llvmpipe's shaders
  double scene_start_s = capture.frame.stamp_s;  // stamp reached at the start of the current simulator's run
  double scene_s = 0.0;
  double last_stamp_s = capture.frame.stamp_s;
  std::int64_t captures = 0;
  for (auto _ : state) {
    for (int i = 0; i < kCapturesPerIteration; ++i) {
      if (!simulator->next(capture)) {  // the 10 s scene ran out: start again, untimed
        state.PauseTiming();
        scene_s += last_stamp_s - scene_start_s;
        simulator = std::make_unique<Simulator>(scene, options);
        scene_start_s = last_stamp_s = 0.0;
        state.ResumeTiming();
        simulator->next(capture);
      }
      last_stamp_s = capture.frame.stamp_s;
      benchmark::DoNotOptimize(capture.frame.depth_m.data);
      ++captures;
    }
  }
  scene_s += last_stamp_s - scene_start_s;
  state.counters["captures_per_s"] = benchmark::Counter(static_cast<double>(captures), benchmark::Counter::kIsRate);
  state.counters["scene_s_per_s"] = benchmark::Counter(scene_s, benchmark::Counter::kIsRate);
  state.counters["cameras"] = static_cast<double>(scene.cameras.size());
  state.counters["people"] = static_cast<double>(scene.people.size());
  state.counters["renderer_processes"] = static_cast<double>(simulator->renderer_processes());
  state.SetLabel(simulator->renderer_description());
}
BENCHMARK(BM_SimulatorDefaultScene)->Args({1, 0})->Args({2, 0})->Args({1, 1})->Args({2, 1})->Args({3, 1})->Args({4, 1})->ArgNames({"threads", "processes"})->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()
    ->Iterations(3);

}  // namespace
}  // namespace mvskel::sim::simulator

BENCHMARK_MAIN();
