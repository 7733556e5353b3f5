#include "mvskel/pipeline/bench.hpp"

#include <chrono>
#include <sstream>

#include "mvskel/core/error.hpp"
#include "mvskel/pipeline/detectors.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/simulator.hpp"
#include "mvskel/tracker/detector/detector.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::pipeline {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The world-frame skeletons of one detection, for the raw single-view method.
std::vector<eval::metrics::EstimatedPerson> raw_people(const core::Detection& d, const core::CameraRig& rig) {
  std::vector<eval::metrics::EstimatedPerson> out;
  const core::Isometry3& T = rig.cameras.at(static_cast<std::size_t>(d.camera_index)).T_world_colour;
  for (std::size_t s = 0; s < d.skeletons.size(); ++s) {
    eval::metrics::EstimatedPerson p;
    p.id = static_cast<int>(s);
    for (int j = 0; j < core::kNumJoints; ++j) {
      const core::DetectedJoint& dj = d.skeletons[s].joints[j];
      p.valid[j] = dj.valid;
      p.p_world_m[j] = dj.valid ? Eigen::Vector3d(T * dj.p_camera_m) : Eigen::Vector3d::Zero();
    }
    out.push_back(p);
  }
  return out;
}

// Validated tracks as estimates: the UKF's joints, or one MAF_k baseline's.
std::vector<eval::metrics::EstimatedPerson> track_people(const std::vector<core::TrackEstimate>& tracks,
                                                         int maf_window) {
  std::vector<eval::metrics::EstimatedPerson> out;
  for (const core::TrackEstimate& t : tracks) {
    if (!t.validated) continue;
    eval::metrics::EstimatedPerson p;
    p.id = static_cast<int>(t.id);
    for (int j = 0; j < core::kNumJoints; ++j) p.p_world_m[j] = Eigen::Vector3d::Zero();
    if (maf_window == 0) {
      for (int j = 0; j < core::kNumJoints; ++j) {
        p.valid[j] = t.joints[j].present;
        if (p.valid[j]) p.p_world_m[j] = t.joints[j].p_world_m;
      }
    } else {
      for (const core::BaselineEstimate& b : t.baselines) {
        if (b.window != maf_window) continue;
        for (int j = 0; j < core::kNumJoints; ++j) {
          p.valid[j] = b.joints[j].present;
          if (p.valid[j]) p.p_world_m[j] = b.joints[j].p_world_m;
        }
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

BenchResult run_bench(const sim::scene::Scene& scene, const BenchOptions& options, const ProgressCallback& progress) {
  sim::SimulatorOptions sim_opts;
  sim_opts.cameras = options.cameras;
  sim_opts.duration_s = options.duration_s;
  sim::Simulator simulator(scene, sim_opts);

  // The tracker is handed the calibration the scene gives it (with any injected error); the
  // evaluator projects onto C0 with the true one, as the paper's annotators clicked true pixels.
  const core::CameraRig tracker_rig = scene.tracker_rig();
  const std::string file = scene.path.string();
  tracker::fusion::FusionSettings fusion_settings = pipeline::fusion_settings(scene);
  tracker::detector::DetectorSettings detector_settings = pipeline::detector_settings(scene);
  if (!options.backend.empty()) detector_settings.backend = options.backend;

  BenchResult r;
  r.scene_name = scene.path.stem().string();
  r.backend = detector_settings.backend;
  eval::metrics::PoseEvalOptions eval_opts;
  eval_opts.match_gate_m = options.mot_gate_m;
  eval_opts.keep_samples = options.keep_samples;
  r.pose = eval::metrics::PoseEvaluation(simulator.true_rig(), 0, eval_opts);
  r.tracking = std::make_unique<eval::metrics::MotAccumulator>();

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
    const std::vector<core::PersonPose> truth = simulator.poses_at(t);
    const std::vector<eval::metrics::EstimatedPerson> ukf = track_people(tracks, 0);
    r.pose.add(eval::metrics::kMethodUkf, t, truth, ukf);
    for (int k : fusion_settings.maf_windows) {
      const std::string name = "MAF_" + std::to_string(k);
      r.pose.add(name, t, truth, track_people(tracks, k));
    }
    r.tracking->update_people(static_cast<std::int64_t>(r.stamp_of_frame.size()), truth, ukf, options.mot_gate_m);
    r.stamp_of_frame.push_back(t);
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

    r.pose.add(eval::metrics::kMethodRaw, detection.stamp_s, simulator.poses_at(detection.stamp_s),
               raw_people(detection, tracker_rig));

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

  r.info = {{"scene", scene.path.string()}, {"seed", scene.seed}, {"duration_s", simulator.duration_s()},
            {"cameras", r.cameras_used}, {"people", scene.people.size()}, {"backend", r.backend},
            {"captures", r.captures}, {"renderer", simulator.renderer_description()},
            {"gate_chi2", fusion.gate()}};
  return r;
}

}  // namespace mvskel::pipeline
