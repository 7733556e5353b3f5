#pragma once
// One track of the fusion node (section III-C: a track T_i is the set of its joint filters): the
// association filter on its centroid, one UKF per joint, the MAF baselines fed with exactly the
// observations the UKF gets, and the counters of its life cycle and of the per-joint checks.
// Plain data; the parts of the fusion (track_pool, track_update, track_output) act on it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "fusion/centroid_filter.hpp"
#include "fusion/left_right.hpp"
#include "mvskel/core/joints.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"
#include "mvskel/tracker/fusion/moving_average.hpp"
#include "mvskel/tracker/fusion/ukf.hpp"

namespace mvskel::tracker::fusion {

// The limb bones of the bone-length prior, parent joint first (JointFilterSettings::bone_length_sigma_m):
// the consecutive joints of each side of each limb chain (upper arm, forearm, thigh, shank).
struct Bone {
  core::Joint parent = core::Joint::Head, child = core::Joint::Head;
};
inline constexpr std::size_t kBonesPerSide = std::tuple_size_v<decltype(LimbChain::right)> - 1;
inline constexpr std::array<Bone, 2 * kLimbChains.size() * kBonesPerSide> kBones = [] {
  std::array<Bone, 2 * kLimbChains.size() * kBonesPerSide> bones{};
  std::size_t n = 0;
  for (const LimbChain& chain : kLimbChains)
    for (const auto& side : {chain.right, chain.left})
      for (std::size_t k = 0; k < kBonesPerSide; ++k) bones[n++] = {side[k], side[k + 1]};
  return bones;
}();
static_assert(kBones.size() == 8, "upper arms, forearms, thighs, shanks");
// The lengths a track's bone estimate is the median of: its last this many (a few seconds of a
// person seen by one camera at 30 Hz), so that a relabelled or restarted limb is forgotten.
inline constexpr std::size_t kBoneLengthWindow = 63;

// One bone's last lengths (a ring) and how many were ever taken.
struct BoneLengthSamples {
  std::array<float, kBoneLengthWindow> m{};
  std::uint64_t taken = 0;
};

struct TrackState {
  bool alive = false;
  std::uint64_t id = 0;
  double created_s = 0.0, last_seen_s = 0.0;
  int detections = 0;
  bool validated = false;
  CentroidFilter centroid;
  core::JointArray<JointUkf> ukf;
  core::JointArray<double> joint_seen_s{};
  core::JointArray<int> gated_run{};  // consecutive observations refused by the outlier gate, per joint
  core::JointArray<int> depth_refused_run{};  // consecutive lifted depths refused by the depth check, per joint
  std::array<int, kLimbChains.size()> mirrored_run{};  // consecutive detections with the chain mirrored
  std::vector<core::JointArray<MovingAverage>> maf;    // one set per MAF window, allocated with the slot
  std::array<BoneLengthSamples, kBones.size()> bone_lengths{};
};

// A joint's filter is running at t: started, and last seen within reset_after_s. Otherwise its
// next observation restarts it, and it is neither output nor compared by the left/right check.
inline bool joint_running(const TrackState& track, int joint, double t, const JointFilterSettings& s) {
  return track.ukf[joint].initialised() && t - track.joint_seen_s[joint] <= s.reset_after_s;
}

// The chi-square gates and bounds of the fusion, derived once from its settings.
struct FusionGates {
  double association = 0.0;  // centroid d^2: chi_square_quantile(gate_probability, 2)
  // Per-joint outlier gate on d^2 (3 dof for a position, 2 for a bearing); infinity when off.
  double joint = std::numeric_limits<double>::infinity();
  double joint_bearing = std::numeric_limits<double>::infinity();
  double depth = std::numeric_limits<double>::infinity();  // the bearing model's depth check (1 dof)
  // Left/right check: the gate on a chain's summed d^2 over n compared joints (3n dof), by n.
  std::array<double, 2 * std::tuple_size_v<decltype(LimbChain::right)> + 1> left_right{};
  double max_output_var_m2 = 0.0;  // joint_filter.max_output_sigma_m squared

  static FusionGates of(const FusionSettings& s);
};

}  // namespace mvskel::tracker::fusion
