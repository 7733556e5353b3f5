#include "mvskel/pipeline/bench.hpp"

#include <chrono>
#include <sstream>

#include "mvskel/core/error.hpp"
#include "mvskel/pipeline/detectors.hpp"
#include "mvskel/pipeline/run_scorer.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/simulator.hpp"
#include "mvskel/tracker/detector/detector.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::pipeline {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace

BenchResult run_bench(const sim::scene::Scene& scene, const BenchOptions& options, const ProgressCallback& progress) {
  sim::SimulatorOptions sim_opts;
  sim_opts.cameras = options.cameras;
  sim_opts.duration_s = options.duration_s;
  sim_opts.threads = options.sim_threads;
  sim_opts.gl = options.gl;
  sim_opts.renderer_processes = options.renderer_processes;
  sim::Simulator simulator(scene, sim_opts);

  // The tracker is handed the calibration the scene gives it (with any injected error); the
  // evaluator projects onto C0 with the true one, as the paper's annotators clicked true pixels.
  const core::CameraRig tracker_rig = scene.tracker_rig();
  const std::string file = scene.path.string();
  tracker::detector::DetectorSettings detector_settings = pipeline::detector_settings(scene);
  if (!options.backend.empty()) detector_settings.backend = options.backend;
  tracker::fusion::FusionSettings fusion_settings = pipeline::fusion_settings(scene, detector_settings.backend);
  if (options.paper) {
    fusion_settings = tracker::fusion::paper_fusion_settings();
    detector_settings.lifting.inward_offsets = false;
    detector_settings.lifting.chest_rule = tracker::detector::ChestRule::Original;
  }

  BenchResult r;
  r.scene_name = scene.path.stem().string();
  r.backend = detector_settings.backend;
  RunScorer scorer(r, simulator.true_rig(), tracker_rig, fusion_settings.maf_windows, options,
                   camera_depth_ranges(scene, options.cameras));

  // The simulated backend reads each capture's ground truth from this slot, posted just before
  // its frame is detected; nothing else in the detector sees the truth.
  tracker::detector::TruthSlot truth;
  std::vector<std::unique_ptr<tracker::detector::Detector>> detectors =
      make_detectors(detector_settings, tracker_rig, scene.seed, file, truth.source());

  tracker::fusion::Fusion fusion(tracker_rig, fusion_settings);
  std::vector<core::TrackEstimate> tracks;
  // The newest capture stamp pushed so far and the wall-clock instant of its capture's detection
  // finishing: when a buffered detection is applied, its latency is the buffering it waited in
  // scene time plus the compute it took.
  double newest_stamp_s = 0.0;
  std::map<std::pair<int, std::uint64_t>, double> compute_ms_of;  // (camera, frame) -> detect ms

  tracker::fusion::FusionHooks hooks;
  hooks.after_apply = [&](const tracker::fusion::FusionUpdate& u) {
    const core::Detection& d = *u.detection;
    const double t = d.stamp_s;
    fusion.tracks_at(t, tracks);
    scorer.add_tracks(t, tracks, simulator.poses_at(t));
    r.buffering_latency_s.add(newest_stamp_s - t);
    const auto it = compute_ms_of.find({d.camera_index, d.frame_index});
    if (it != compute_ms_of.end()) {
      r.latency_ms.add(1000.0 * (newest_stamp_s - t) + it->second);
      compute_ms_of.erase(it);
    }
  };
  fusion.set_hooks(hooks);

  const std::size_t total = simulator.capture_count();
  sim::SimulatedCapture capture;
  for (;;) {
    auto t0 = Clock::now();
    if (!simulator.next(capture)) break;
    r.times.simulate_ms.add(ms_since(t0));
    ++r.captures;

    const auto ci = static_cast<std::size_t>(capture.frame.camera_index);
    t0 = Clock::now();
    truth.post(&capture.truth);
    const core::Detection detection = detectors.at(ci)->detect(capture.frame);
    const double detect_ms = ms_since(t0);
    r.times.detect_ms.add(detect_ms);
    ++r.detections;

    scorer.add_detection(detection, simulator.poses_at(detection.stamp_s));

    newest_stamp_s = std::max(newest_stamp_s, detection.stamp_s);
    t0 = Clock::now();
    compute_ms_of[{detection.camera_index, detection.frame_index}] = detect_ms;
    fusion.push(detection);
    const double fuse_ms = ms_since(t0);
    r.times.fuse_ms.add(fuse_ms);
    if (progress) progress(simulator.delivered(), total);
  }
  fusion.flush();
  r.fusion_stats = fusion.stats();
  r.cameras_used = options.cameras.empty() ? static_cast<int>(scene.cameras.size()) : static_cast<int>(options.cameras.size());

  r.playback.room_size_m = scene.room.size_m;
  r.playback.wall_height_m = scene.room.wall_height_m;
  r.info = {{"scene", scene.path.string()}, {"seed", scene.seed}, {"duration_s", simulator.duration_s()},
            {"cameras", r.cameras_used}, {"people", scene.people.size()}, {"backend", r.backend},
            {"captures", r.captures}, {"renderer", simulator.renderer_description()},
            {"simulator_threads", simulator.threads()}, {"renderer_processes", simulator.renderer_processes()},
            {"gate_chi2", fusion.gate()}};
  return r;
}

}  // namespace mvskel::pipeline
