#include "mvskel/pipeline/run_scorer.hpp"

#include <algorithm>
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

std::vector<eval::metrics::DepthRange> camera_depth_ranges(const sim::scene::Scene& scene,
                                                           const std::vector<std::string>& used) {
  std::vector<eval::metrics::DepthRange> ranges;
  for (const sim::scene::SceneCamera& c : scene.cameras) {
    const bool in_run = used.empty() || std::find(used.begin(), used.end(), c.name) != used.end();
    ranges.push_back(in_run ? eval::metrics::DepthRange{c.sensor.depth.min_range_m, c.sensor.depth.max_range_m}
                            : eval::metrics::DepthRange{1.0, 0.0});
  }
  return ranges;
}

RunScorer::RunScorer(BenchResult& result, const core::CameraRig& true_rig, core::CameraRig tracker_rig,
                     std::vector<int> maf_windows, const BenchOptions& options,
                     std::vector<eval::metrics::DepthRange> depth_ranges)
    : r_(result), tracker_rig_(std::move(tracker_rig)), maf_windows_(std::move(maf_windows)),
      mot_gate_m_(options.mot_gate_m) {
  eval::metrics::PoseEvalOptions eval_opts;
  eval_opts.match_gate_m = options.mot_gate_m;
  eval_opts.keep_samples = options.keep_samples;
  eval_opts.depth_range_m = std::move(depth_ranges);
  r_.pose = eval::metrics::PoseEvaluation(true_rig, 0, eval_opts);
  r_.tracking = std::make_unique<eval::metrics::MotAccumulator>();
  r_.playback.cameras = true_rig.cameras;
}

void RunScorer::add_detection(const core::Detection& d, std::span<const core::PersonPose> truth) {
  std::vector<eval::metrics::EstimatedPerson> raw = raw_people(d, tracker_rig_);
  r_.pose.add(eval::metrics::kMethodRaw, d.stamp_s, truth, raw);
  latest_raw_[d.camera_index] = std::move(raw);
}

void RunScorer::add_tracks(double t, const std::vector<core::TrackEstimate>& tracks,
                           std::span<const core::PersonPose> truth) {
  const std::vector<eval::metrics::EstimatedPerson> ukf = track_people(tracks, 0);
  r_.pose.add(eval::metrics::kMethodUkf, t, truth, ukf);
  const bool playback = t >= next_playback_s_;
  eval::report::PlaybackFrame frame;
  if (playback) {
    next_playback_s_ = t + eval::report::kPlaybackPeriod_s;
    frame.stamp_s = t;
    for (const core::PersonPose& p : truth) {
      eval::metrics::EstimatedPerson e;
      e.id = p.person_id;
      e.p_world_m = p.p_world_m;
      e.valid.fill(true);
      frame.truth.push_back(e);
    }
    frame.methods[eval::metrics::kMethodUkf] = ukf;
    for (const auto& [camera, people] : latest_raw_) {
      const auto c = static_cast<std::size_t>(camera);
      const std::string name = c < tracker_rig_.cameras.size() ? tracker_rig_.cameras[c].name : std::to_string(camera);
      frame.methods[std::string(eval::metrics::kMethodRaw) + " " + name] = people;
    }
  }
  for (int k : maf_windows_) {
    std::vector<eval::metrics::EstimatedPerson> maf = track_people(tracks, k);
    r_.pose.add("MAF_" + std::to_string(k), t, truth, maf);
    if (playback) frame.methods["MAF_" + std::to_string(k)] = std::move(maf);
  }
  if (playback) r_.playback.frames.push_back(std::move(frame));
  r_.tracking->update_people(static_cast<std::int64_t>(r_.stamp_of_frame.size()), truth, ukf, mot_gate_m_);
  r_.stamp_of_frame.push_back(t);
}

}  // namespace mvskel::pipeline
