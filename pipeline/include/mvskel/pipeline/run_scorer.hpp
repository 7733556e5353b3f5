#pragma once
// Scoring a run against exact ground truth, the one way both the in-process bench and the camera
// network's monitor do it, so that the two give the same figures for the same tracks: every
// detection's raw single-view skeletons against the people at its stamp (method "raw"), and the
// validated tracks output after each applied detection (UKF, and each MAF_k baseline they carry)
// against the people at the tracks' stamp, with CLEAR MOT on the UKF's.
#include <map>
#include <span>
#include <vector>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/core/track.hpp"
#include "mvskel/pipeline/bench.hpp"

namespace mvskel::pipeline {

// The depth range of each of the scene's cameras, in rig order (its sensor model's); a camera
// not among `used` (names; empty = all) gets an empty range, so no one counts as in its view.
std::vector<eval::metrics::DepthRange> camera_depth_ranges(const sim::scene::Scene& scene,
                                                           const std::vector<std::string>& used = {});

class RunScorer {
 public:
  // Fills result.pose, result.tracking, result.stamp_of_frame and result.playback.frames (one
  // frame per eval::report::kPlaybackPeriod_s of output time). `true_rig` places the
  // reprojection error's reference camera C0 (the paper's annotators clicked true pixels);
  // `tracker_rig` is the calibration the detections were lifted with (raw skeletons go to the
  // world through it). `maf_windows` are the baselines to score (FusionSettings::maf_windows).
  // `depth_ranges` (one per true_rig camera, or empty) decide which GT people are in view of two
  // or more cameras (eval::metrics::PoseEvalOptions::depth_range_m): camera_depth_ranges(scene).
  RunScorer(BenchResult& result, const core::CameraRig& true_rig, core::CameraRig tracker_rig,
            std::vector<int> maf_windows, const BenchOptions& options,
            std::vector<eval::metrics::DepthRange> depth_ranges);

  // The raw method: `truth` is the people at detection.stamp_s.
  void add_detection(const core::Detection& detection, std::span<const core::PersonPose> truth);
  // The fused methods at one output instant: `truth` is the people at stamp_s.
  void add_tracks(double stamp_s, const std::vector<core::TrackEstimate>& tracks,
                  std::span<const core::PersonPose> truth);

 private:
  BenchResult& r_;
  core::CameraRig tracker_rig_;
  std::vector<int> maf_windows_;
  double mot_gate_m_;
  std::map<int, std::vector<eval::metrics::EstimatedPerson>> latest_raw_;  // by camera index
  double next_playback_s_ = -1e300;
};

}  // namespace mvskel::pipeline
