#pragma once
// The end-to-end run: simulator -> one detector per camera -> fusion (the
// paper's UKF, with MAF_30 / MAF_40 on the very same associations) -> evaluation against ground
// truth sampled at exactly the instant each output refers to. In one process, streaming: nothing
// touches the disk unless a report folder is asked for.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"
#include "mvskel/eval/report/playback.hpp"
#include "mvskel/sim/render/gl_context.hpp"
#include "mvskel/sim/scene/scene.hpp"
#include "mvskel/sim/simulator.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"

namespace mvskel::pipeline {

struct BenchOptions {
  std::optional<double> duration_s;   // override the scene's
  std::vector<std::string> cameras;   // subset by name (the reference camera C0 stays scene camera 0)
  std::string backend;                // override the scene's detector backend ("simulated", "movenet", "posenet")
  double mot_gate_m = 0.5;            // centroid gate for GT-to-track matching (docs/metrics.md)
  bool keep_samples = true;           // per-joint samples for the plots
  int sim_threads = 0;                // sim::SimulatorOptions::threads (0: one worker per core)
  sim::render::GlApi gl = sim::render::GlApi::Auto;// the simulator's GL contexts
  sim::RendererProcesses renderer_processes = sim::RendererProcesses::Auto;  // where they live (simulator.hpp)
  // The paper's system instead of the scene's settings: tracker::fusion::paper_fusion_settings()
  // and the lifter without inward offsets (the scene's other detector settings kept).
  bool paper = false;
};

// Wall-clock compute time per stage (the only wall-clock figures: they never feed results).
struct StageTimes {
  eval::metrics::RunningStats simulate_ms;  // render + sensor model + registration, per capture
  eval::metrics::RunningStats detect_ms;    // 2D backend + lifting, per capture
  eval::metrics::RunningStats fuse_ms;      // Fusion::push (incl. the updates it triggers), per detection
};

struct BenchResult {
  std::string scene_name;
  int cameras_used = 0;
  std::size_t captures = 0;
  std::size_t detections = 0;
  std::string backend;
  eval::metrics::PoseEvaluation pose;                       // methods: UKF, MAF_30, MAF_40, raw
  std::unique_ptr<eval::metrics::MotAccumulator> tracking;  // the fused tracks (MAF shares their ids)
  std::vector<double> stamp_of_frame;              // MOT frame -> stamp
  tracker::fusion::FusionStats fusion_stats;
  StageTimes times;
  eval::metrics::RunningStats buffering_latency_s;  // capture stamp -> applied (scene time: the late window)
  eval::metrics::RunningStats latency_ms;           // capture -> fused output: buffering + detect + fuse compute
  nlohmann::json info;
  eval::report::Playback playback;                  // report.html's 3D playback (RunScorer samples it)
};

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

BenchResult run_bench(const sim::scene::Scene& scene, const BenchOptions& options,
                      const ProgressCallback& progress = {});

}  // namespace mvskel::pipeline
