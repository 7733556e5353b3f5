#include "mvskel/pipeline/run_scorer.hpp"

#include <string>
#include <utility>

namespace mvskel::pipeline {
namespace {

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

RunScorer::RunScorer(BenchResult& result, const core::CameraRig& true_rig, core::CameraRig tracker_rig,
                     std::vector<int> maf_windows, const BenchOptions& options)
    : r_(result), tracker_rig_(std::move(tracker_rig)), maf_windows_(std::move(maf_windows)),
      mot_gate_m_(options.mot_gate_m) {
  eval::metrics::PoseEvalOptions eval_opts;
  eval_opts.match_gate_m = options.mot_gate_m;
  eval_opts.keep_samples = options.keep_samples;
  r_.pose = eval::metrics::PoseEvaluation(true_rig, 0, eval_opts);
  r_.tracking = std::make_unique<eval::metrics::MotAccumulator>();
}

void RunScorer::add_detection(const core::Detection& d, std::span<const core::PersonPose> truth) {
  r_.pose.add(eval::metrics::kMethodRaw, d.stamp_s, truth, raw_people(d, tracker_rig_));
}

void RunScorer::add_tracks(double t, const std::vector<core::TrackEstimate>& tracks,
                           std::span<const core::PersonPose> truth) {
  const std::vector<eval::metrics::EstimatedPerson> ukf = track_people(tracks, 0);
  r_.pose.add(eval::metrics::kMethodUkf, t, truth, ukf);
  for (int k : maf_windows_) r_.pose.add("MAF_" + std::to_string(k), t, truth, track_people(tracks, k));
  r_.tracking->update_people(static_cast<std::int64_t>(r_.stamp_of_frame.size()), truth, ukf, mot_gate_m_);
  r_.stamp_of_frame.push_back(t);
}

}  // namespace mvskel::pipeline
