#pragma once
// A track's measurement update with one associated skeleton (section III-C): the centroid filter,
// then, beyond the paper and off by default, the left/right check of the limb chains
// (left_right.hpp, docs/fusion.md section 4), then every valid joint: a filter that is not
// running restarts at the observation, a running one is predicted and updated unless the
// per-joint outlier gate refuses the observation, and the MAF baselines get exactly what the UKF
// gets.
#include "fusion/measurement.hpp"
#include "fusion/track_state.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {

class TrackUpdater {
 public:
  // Both must outlive the updater. `cameras`: the network's size (with two or more, a filter whose
  // depths are refused outlier_reset_after times in a row restarts, and the bone-length prior
  // acts; docs/fusion.md section 4).
  TrackUpdater(const FusionSettings& settings, const FusionGates& gates, int cameras);

  // The full update: centroid predicted to t and updated, then update_joints(). The check may
  // mirror chains of `skeleton`.
  void update(TrackState& track, WorldSkeleton& skeleton, double t, FusionStats& stats);
  // The joints alone (a new track's first skeleton, whose centroid started the filter), the
  // detection count and the validation rule.
  void update_joints(TrackState& track, WorldSkeleton& skeleton, double t, FusionStats& stats);

 private:
  // Mirrors a chain of `skeleton` that fits the track only mirrored, or after repeated mirrors
  // relabels the track's own chain instead.
  void check_left_right(TrackState& track, WorldSkeleton& skeleton, double t, FusionStats& stats);

  // One joint under each measurement model (fusion_settings.hpp MeasurementKind).
  void update_position_joint(TrackState& track, WorldSkeleton& skeleton, int joint, double t, FusionStats& stats);
  void update_bearing_joint(TrackState& track, WorldSkeleton& skeleton, int joint, double t, FusionStats& stats);
  // The bone-length prior: each bone both of whose ends were observed at t adds its fused length
  // to its samples; with enough of them, the child's filter gets the median as a range from the
  // parent's fused position.
  void constrain_bones(TrackState& track, double t, FusionStats& stats);
  // Starts a joint's filter at p with covariance R (its baselines restart too).
  void restart(TrackState& track, int joint, double t, const Eigen::Vector3d& p_world_m, const Eigen::Matrix3d& R_m2);
  // The joint was seen at t: its gate run ends, and the baselines get the lifted point if given.
  void observed(TrackState& track, int joint, double t, const Eigen::Vector3d* p_world_m);

  const FusionSettings& s_;
  const FusionGates& gates_;
  const bool restart_on_refused_depths_;
  // The bone-length prior needs a second camera too: with one, a limb end whose depth is refused
  // has the prior as its only along-ray information, and a wrong parent carries it along.
  const bool bone_length_prior_;
  core::JointArray<JointPrediction> predictions_{};  // scratch of the check
};

}  // namespace mvskel::tracker::fusion
