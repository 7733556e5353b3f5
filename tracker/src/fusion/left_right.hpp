#pragma once
// Left/right label check of a detected skeleton against its track (beyond the paper).
//
// 2D pose detectors confuse a person's sides one limb chain at a time: OpenPose swaps crossing
// legs, and MoveNet labels a person seen from behind as if facing the camera, mirroring both arm
// and leg chains (tests/cnn/rendered_frames_test.cpp counts 3-6 of 24 people so). Lifted and moved
// to the world, such a chain lands on the other side's joint filters, which the per-joint outlier
// gate then refuses until it resets them onto the wrong side. The track's prediction tells which
// labelling fits: docs/fusion.md (section 4, left/right check) gives the rule.
#include <array>

#include <Eigen/Core>

#include "fusion/measurement.hpp"
#include "mvskel/core/joints.hpp"

namespace mvskel::tracker::fusion {

// A right chain and its left mirror, joint by joint.
struct LimbChain {
  std::array<core::Joint, 3> right, left;
};

inline constexpr std::array<LimbChain, 2> kLimbChains{{
    {{core::Joint::RShoulder, core::Joint::RElbow, core::Joint::RWrist},
     {core::Joint::LShoulder, core::Joint::LElbow, core::Joint::LWrist}},
    {{core::Joint::RHip, core::Joint::RKnee, core::Joint::RAnkle},
     {core::Joint::LHip, core::Joint::LKnee, core::Joint::LAnkle}},
}};

// A track joint's position predicted to the detection's stamp, for the check; `usable` false for
// a joint whose filter is not running (never seen, or unseen past reset_after_s).
struct JointPrediction {
  bool usable = false;
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d P_m2 = Eigen::Matrix3d::Identity();
};

// Sums of squared Mahalanobis distances d^2 = nu' (P + R)^-1 nu of a chain's observed joints to
// the track's predictions, as labelled and mirrored, over the observed joints whose own and
// mirror filters are both usable (`joints` of them, so both sums have 3 * joints degrees of freedom).
struct ChainFit {
  double as_labelled_d2 = 0.0;
  double mirrored_d2 = 0.0;
  int joints = 0;
  int closer_mirrored = 0;  // of those joints, how many lie closer (in d^2) to the mirror's prediction
};

ChainFit fit_chain(const core::JointArray<JointPrediction>& track, const WorldSkeleton& observed,
                   const LimbChain& chain);

// Exchanges the chain's right and left joints of `skeleton` (the centroid is symmetric in them).
void mirror_chain(WorldSkeleton& skeleton, const LimbChain& chain);

}  // namespace mvskel::tracker::fusion
