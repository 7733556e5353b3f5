#include "fusion/track_update.hpp"

#include <algorithm>
#include <utility>

namespace mvskel::tracker::fusion {

TrackUpdater::TrackUpdater(const FusionSettings& settings, const FusionGates& gates) : s_(settings), gates_(gates) {}

void TrackUpdater::update(TrackState& tr, WorldSkeleton& w, double t, FusionStats& stats) {
  tr.centroid.predict(t, s_.association.centroid_accel_psd_m2ps3);
  tr.centroid.update(w.centroid_xy_m, w.centroid_R_m2);
  update_joints(tr, w, t, stats);
}

void TrackUpdater::update_joints(TrackState& tr, WorldSkeleton& w, double t, FusionStats& stats) {
  const JointFilterSettings& jf = s_.joint_filter;
  if (jf.left_right_gate_probability > 0.0) check_left_right(tr, w, t, stats);
  for (int i = 0; i < core::kNumJoints; ++i) {
    const WorldJoint& z = w.joints[i];
    if (!z.valid) continue;
    JointUkf& f = tr.ukf[i];
    bool restart = !joint_running(tr, i, t, jf);
    if (!restart) {
      f.predict(t, jf.accel_psd_m2ps3);
      const double d2 = f.update(z.p_world_m, z.R_world_m2, gates_.joint);
      if (!(d2 <= gates_.joint)) {
        // Refused: neither filter nor baseline sees it, and the joint does not count as seen.
        ++stats.joints_gated_out;
        if (++tr.gated_run[i] < jf.outlier_reset_after) continue;
        // The detector keeps seeing the joint where the filter does not expect it: the filter,
        // not the detector, has lost the joint.
        ++stats.joints_reset_by_gate;
        restart = true;
      }
    }
    if (restart) {
      f.initialise(t, z.p_world_m, z.R_world_m2, jf.initial_velocity_variance_m2ps2);
      for (auto& set : tr.maf) set[i].clear();
    }
    tr.gated_run[i] = 0;
    for (auto& set : tr.maf) set[i].push(z.p_world_m);
    tr.joint_seen_s[i] = std::max(tr.joint_seen_s[i], t);
  }
  ++tr.detections;
  tr.last_seen_s = std::max(tr.last_seen_s, t);
  tr.validated = tr.validated || tr.detections >= s_.life_cycle.validate_after;
}

void TrackUpdater::check_left_right(TrackState& tr, WorldSkeleton& w, double t, FusionStats& stats) {
  const JointFilterSettings& jf = s_.joint_filter;
  for (const LimbChain& chain : kLimbChains)
    for (const auto& side : {chain.right, chain.left})
      for (core::Joint j : side) {
        const int i = core::index(j);
        JointUkf& f = tr.ukf[i];
        JointPrediction& pred = predictions_[i];
        pred.usable = joint_running(tr, i, t, jf);
        if (!pred.usable) continue;
        f.predict(t, jf.accel_psd_m2ps3);  // the update predicts to the same stamp: dt = 0 there
        pred.p_world_m = f.x().head<3>();
        pred.P_m2 = f.P().topLeftCorner<3, 3>();
      }
  for (std::size_t c = 0; c < kLimbChains.size(); ++c) {
    const LimbChain& chain = kLimbChains[c];
    const ChainFit fit = fit_chain(predictions_, w, chain);
    if (fit.joints == 0) continue;
    const double g = gates_.left_right[static_cast<std::size_t>(fit.joints)];
    // A mirror is a chain that fails as labelled, passes mirrored, and every one of whose
    // compared joints (two at least) fits its mirror better. One wild joint fails both tests,
    // or is outvoted by its chain: the outlier gate's case, not a mirror.
    const bool mirrored =
        fit.joints >= 2 && fit.closer_mirrored == fit.joints && fit.as_labelled_d2 > g && fit.mirrored_d2 <= g;
    if (!mirrored) {
      tr.mirrored_run[c] = 0;
      continue;
    }
    if (++tr.mirrored_run[c] < jf.left_right_track_flip_after) {
      mirror_chain(w, chain);
      ++stats.chains_mirrored;
      continue;
    }
    // The detections keep disagreeing with the track: the track's labels are the wrong ones.
    for (std::size_t k = 0; k < chain.right.size(); ++k) {
      const int r = core::index(chain.right[k]), l = core::index(chain.left[k]);
      std::swap(tr.ukf[r], tr.ukf[l]);
      std::swap(tr.joint_seen_s[r], tr.joint_seen_s[l]);
      std::swap(tr.gated_run[r], tr.gated_run[l]);
      for (auto& set : tr.maf) std::swap(set[r], set[l]);
    }
    tr.mirrored_run[c] = 0;
    ++stats.track_chains_flipped;
  }
}

}  // namespace mvskel::tracker::fusion
