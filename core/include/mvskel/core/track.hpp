#pragma once
// What the fusion node outputs per track (section III-C: a track T_i is the set of its joint
// filters' states). Plain data; the JSON-lines form is in jsonl.hpp / docs/formats.md.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/joints.hpp"

namespace mvskel::core {

struct JointEstimate {
  // False: this joint's filter was never initialised (or its observations are older than
  // reset_after_s); nothing else in the struct is meaningful and writers skip it.
  bool present = false;
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov_p_m2 = Eigen::Matrix3d::Zero();  // position block of the filter covariance
  double confidence = 0.0;                              // in [0, 1], docs/fusion.md
  double last_seen_s = 0.0;                             // stamp of its last observation
};

struct BaselineJoint {
  bool present = false;
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  int samples = 0;  // observations averaged (<= window)
};

struct BaselineEstimate {
  int window = 0;  // k of MAF_k
  JointArray<BaselineJoint> joints{};
};

struct TrackEstimate {
  std::uint64_t id = 0;
  double stamp_s = 0.0;      // the time this estimate is for
  double created_s = 0.0;    // stamp of the detection that started the track
  double last_seen_s = 0.0;  // stamp of its last associated skeleton
  int detections = 0;        // skeletons associated so far
  bool validated = false;    // detections >= validate_after
  Eigen::Vector2d centroid_xy_m = Eigen::Vector2d::Zero();     // ground plane, world frame
  Eigen::Vector2d centroid_v_xy_mps = Eigen::Vector2d::Zero();
  JointArray<JointEstimate> joints{};        // the UKF output
  std::vector<BaselineEstimate> baselines;   // MAF_k, one per configured window

  double age_s() const { return stamp_s - created_s; }
};

}  // namespace mvskel::core
