#include "fusion/track_update.hpp"

#include <algorithm>
#include <utility>

#include "fusion/measurement.hpp"

namespace mvskel::tracker::fusion {

TrackUpdater::TrackUpdater(const FusionSettings& settings, const FusionGates& gates, int cameras)
    : s_(settings),
      gates_(gates),
      restart_on_refused_depths_(cameras >= 2),
      bone_length_prior_(cameras >= 2 && settings.joint_filter.bone_length_sigma_m > 0.0) {}

void TrackUpdater::update(TrackState& tr, WorldSkeleton& w, double t, FusionStats& stats) {
  tr.centroid.predict(t, s_.association.centroid_accel_psd_m2ps3);
  tr.centroid.update(w.centroid_xy_m, w.centroid_R_m2);
  update_joints(tr, w, t, stats);
}

void TrackUpdater::update_joints(TrackState& tr, WorldSkeleton& w, double t, FusionStats& stats) {
  const JointFilterSettings& jf = s_.joint_filter;
  if (jf.left_right_gate_probability > 0.0) check_left_right(tr, w, t, stats);
  for (int i = 0; i < core::kNumJoints; ++i) {
    if (jf.noise.kind == MeasurementKind::Bearing) update_bearing_joint(tr, w, i, t, stats);
    else update_position_joint(tr, w, i, t, stats);
  }
  if (bone_length_prior_) constrain_bones(tr, t, stats);
  ++tr.detections;
  tr.last_seen_s = std::max(tr.last_seen_s, t);
  tr.validated = tr.validated || tr.detections >= s_.life_cycle.validate_after;
}

void TrackUpdater::constrain_bones(TrackState& tr, double t, FusionStats& stats) {
  const JointFilterSettings& jf = s_.joint_filter;
  std::array<float, kBoneLengthWindow> sorted;
  for (std::size_t b = 0; b < kBones.size(); ++b) {
    const int p = core::index(kBones[b].parent), c = core::index(kBones[b].child);
    // Both ends observed now: both filters were updated at t (a bearing counts), so their means
    // are this instant's fused estimate.
    if (tr.joint_seen_s[p] != t || tr.joint_seen_s[c] != t) continue;
    JointUkf& child = tr.ukf[c];
    if (!tr.ukf[p].initialised() || !child.initialised() || child.stamp_s() != t || tr.ukf[p].stamp_s() != t) continue;
    const Eigen::Vector3d parent_m = tr.ukf[p].x().head<3>();
    const Eigen::Vector3d bone = child.x().head<3>() - parent_m;
    const double length_m = bone.norm();
    BoneLengthSamples& samples = tr.bone_lengths[b];
    samples.m[samples.taken % kBoneLengthWindow] = static_cast<float>(length_m);
    ++samples.taken;
    if (samples.taken < static_cast<std::uint64_t>(jf.bone_length_min_samples)) continue;
    const std::size_t n = std::min<std::size_t>(samples.taken, kBoneLengthWindow);
    std::copy_n(samples.m.begin(), n, sorted.begin());
    float* mid = sorted.data() + n / 2;
    std::nth_element(sorted.data(), mid, sorted.data() + n);
    // The child's distance from the parent's position, as update_range's distance from a
    // "camera" centred on the parent. The parent's own spread along the bone adds to the noise:
    // a parent known only roughly (one camera, its depth refused) must not make the child look
    // certain, or the output bound keeps a wrong limb and the depth check refuses the right depth.
    if (!(length_m > 1e-6)) continue;
    const Eigen::Vector3d u = bone / length_m;
    const double parent_var_m2 = u.dot(tr.ukf[p].P().topLeftCorner<3, 3>() * u);
    Eigen::Isometry3d T_parent_world = Eigen::Isometry3d::Identity();
    T_parent_world.translation() = -parent_m;
    child.update_range(T_parent_world, static_cast<double>(*mid),
                       std::sqrt(jf.bone_length_sigma_m * jf.bone_length_sigma_m + parent_var_m2));
    ++stats.bone_length_updates;
  }
}

namespace {

// Drops the learned lengths of the bones that end at `joint`.
void forget_bones(TrackState& tr, int joint) {
  for (std::size_t b = 0; b < kBones.size(); ++b)
    if (core::index(kBones[b].parent) == joint || core::index(kBones[b].child) == joint) tr.bone_lengths[b] = {};
}

}  // namespace

void TrackUpdater::restart(TrackState& tr, int i, double t, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  tr.ukf[i].initialise(t, p, R, s_.joint_filter.initial_velocity_variance_m2ps2);
  // A restarted filter is a new estimate of the joint: lengths learned from the one it replaces
  // would pull it back to where the filter had lost it.
  forget_bones(tr, i);
  tr.depth_refused_run[i] = 0;
  for (auto& set : tr.maf) set[i].clear();
}

void TrackUpdater::observed(TrackState& tr, int i, double t, const Eigen::Vector3d* p_world_m) {
  tr.gated_run[i] = 0;
  if (p_world_m != nullptr)
    for (auto& set : tr.maf) set[i].push(*p_world_m);
  tr.joint_seen_s[i] = std::max(tr.joint_seen_s[i], t);
}

void TrackUpdater::update_position_joint(TrackState& tr, WorldSkeleton& w, int i, double t, FusionStats& stats) {
  const JointFilterSettings& jf = s_.joint_filter;
  const WorldJoint& z = w.joints[i];
  if (!z.valid) return;
  JointUkf& f = tr.ukf[i];
  if (joint_running(tr, i, t, jf)) {
    f.predict(t, jf.accel_psd_m2ps3);
    const double d2 = f.update(z.p_world_m, z.R_world_m2, gates_.joint);
    if (!(d2 <= gates_.joint)) {
      // Refused: neither filter nor baseline sees it, and the joint does not count as seen.
      ++stats.joints_gated_out;
      if (++tr.gated_run[i] < jf.outlier_reset_after) return;
      // The detector keeps seeing the joint where the filter does not expect it: the filter,
      // not the detector, has lost the joint.
      ++stats.joints_reset_by_gate;
      restart(tr, i, t, z.p_world_m, z.R_world_m2);
      ++stats.joints_started;
    }
  } else {
    restart(tr, i, t, z.p_world_m, z.R_world_m2);
    ++stats.joints_started;
  }
  observed(tr, i, t, &z.p_world_m);
}

void TrackUpdater::update_bearing_joint(TrackState& tr, WorldSkeleton& w, int i, double t, FusionStats& stats) {
  const JointFilterSettings& jf = s_.joint_filter;
  const MeasurementNoise& noise = jf.noise;
  const WorldJoint& z = w.joints[i];
  if (!z.has_bearing) return;
  // A filter starts from a lifted point only (a bearing alone has no depth), with its along-ray
  // spread widened to initial_depth_sigma_m: a first depth may be the wall behind a thin limb.
  const auto start = [&] {
    JointNoise n = noise.joint[i];
    const Eigen::Vector3d p_camera = w.T_camera_world * z.p_world_m;
    n.sigma_depth_m = std::max(n.depth_m(p_camera.z()), noise.initial_depth_sigma_m);
    n.depth_per_m2 = 0.0;
    restart(tr, i, t, z.p_world_m, joint_noise_world(n, *w.T_world_camera, p_camera));
    observed(tr, i, t, &z.p_world_m);
    ++stats.joints_started;
  };
  JointUkf& f = tr.ukf[i];
  if (!joint_running(tr, i, t, jf)) {
    if (z.valid) start();
    return;
  }
  f.predict(t, jf.accel_psd_m2ps3);
  // The bearing's noise: the joint's lateral sigma at its predicted depth, as an angle.
  const double z_pred_m = std::max((w.T_camera_world * Eigen::Vector3d(f.x().head<3>())).z(), 0.1);
  const double sigma_norm = noise.joint[i].lateral_m(z_pred_m) / z_pred_m;
  const double d2 = f.update_bearing(w.T_camera_world, z.bearing, sigma_norm, gates_.joint_bearing);
  if (!(d2 <= gates_.joint_bearing)) {
    ++stats.joints_gated_out;
    if (++tr.gated_run[i] < jf.outlier_reset_after || !z.valid) return;
    ++stats.joints_reset_by_gate;
    start();
    return;
  }
  if (!z.valid) {
    ++stats.bearings_alone;
    observed(tr, i, t, nullptr);
    return;
  }
  // The depth, checked against the track: after the bearing the filter knows where along the ray
  // the joint should be; a depth that disagrees (the floor or wall behind a wrist, a person in
  // front) is refused and the bearing stands alone.
  const double d2_range = f.update_range(w.T_camera_world, z.range_m, z.sigma_range_m, gates_.depth);
  const bool depth_ok = d2_range <= gates_.depth;
  ++(depth_ok ? stats.depths_applied : stats.depths_rejected);
  // Bearings alone do not bound a filter along its rays: one that has picked up a wrong velocity
  // along them (a fast punch seen by one camera) slides on at that speed, every bearing agreeing
  // and every depth refused. Depths refused outlier_reset_after times in a row, from whichever
  // cameras, mean the filter, not the depths, has lost the joint (the outlier gate's argument):
  // it restarts at the lifted point, with the widened along-ray spread of a first observation.
  // Only in a network of several cameras: there a restart onto a wrong surface is undone by the
  // next other camera's bearing, while with one camera nothing would correct it (the depth is
  // taken once the check opens instead).
  if (depth_ok || !restart_on_refused_depths_) {
    tr.depth_refused_run[i] = 0;
  } else if (++tr.depth_refused_run[i] >= jf.outlier_reset_after) {
    ++stats.joints_reset_by_depth;
    start();
    return;
  }
  observed(tr, i, t, depth_ok ? &z.p_world_m : nullptr);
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
      std::swap(tr.depth_refused_run[r], tr.depth_refused_run[l]);
      forget_bones(tr, r);
      forget_bones(tr, l);
      for (auto& set : tr.maf) std::swap(set[r], set[l]);
    }
    tr.mirrored_run[c] = 0;
    ++stats.track_chains_flipped;
  }
}

}  // namespace mvskel::tracker::fusion
