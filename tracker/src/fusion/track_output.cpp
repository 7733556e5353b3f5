#include "fusion/track_output.hpp"

#include <algorithm>
#include <cmath>

namespace mvskel::tracker::fusion {

void estimate_track(const TrackState& tr, double t, const FusionSettings& s, const FusionGates& gates,
                    core::TrackEstimate& e) {
  e.id = tr.id;
  e.stamp_s = t;
  e.created_s = tr.created_s;
  e.last_seen_s = tr.last_seen_s;
  e.detections = tr.detections;
  e.validated = tr.validated;
  CentroidFilter::State cx;
  CentroidFilter::Covariance cP;
  tr.centroid.predicted(t, s.association.centroid_accel_psd_m2ps3, cx, cP);
  e.centroid_xy_m = cx.head<2>();
  e.centroid_v_xy_mps = cx.tail<2>();
  const double ref2 = s.confidence.sigma_ref_m * s.confidence.sigma_ref_m;
  for (int i = 0; i < core::kNumJoints; ++i) {
    core::JointEstimate& je = e.joints[i];
    const double unseen = t - tr.joint_seen_s[i];
    je.present = joint_running(tr, i, t, s.joint_filter);
    JointUkf::State x;
    JointUkf::Covariance P;
    if (je.present) {
      tr.ukf[i].predicted(t, s.joint_filter.accel_psd_m2ps3, x, P);
      je.present = P.topLeftCorner<3, 3>().trace() / 3.0 <= gates.max_output_var_m2;
    }
    if (!je.present) {
      je = core::JointEstimate{};
      continue;
    }
    je.p_world_m = x.head<3>();
    je.v_world_mps = x.tail<3>();
    je.cov_p_m2 = P.topLeftCorner<3, 3>();
    je.last_seen_s = tr.joint_seen_s[i];
    je.confidence =
        std::exp(-std::max(0.0, unseen) / s.confidence.recency_tau_s) * ref2 / (ref2 + je.cov_p_m2.trace() / 3.0);
  }
  e.baselines.resize(tr.maf.size());
  for (std::size_t b = 0; b < tr.maf.size(); ++b) {
    core::BaselineEstimate& be = e.baselines[b];
    be.window = s.maf_windows[b];
    for (int i = 0; i < core::kNumJoints; ++i) {
      core::BaselineJoint& bj = be.joints[i];
      const MovingAverage& m = tr.maf[b][i];
      bj.present = e.joints[i].present && m.count() > 0;
      bj.samples = bj.present ? m.count() : 0;
      bj.p_world_m = bj.present ? m.mean() : Eigen::Vector3d::Zero();
    }
  }
}

}  // namespace mvskel::tracker::fusion
