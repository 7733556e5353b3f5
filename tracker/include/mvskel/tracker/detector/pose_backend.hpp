#pragma once
// A 2D pose estimator behind one interface (section III-B: "the overall system is totally
// independent of the single-view algorithm used"). Backends: a real CNN through OpenCV DNN and a
// simulated detector with an OpenPose-like error model.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/frame.hpp"
#include "mvskel/core/joints.hpp"

namespace mvskel::tracker::detector {

// One person found in the colour image, in the 15-joint model (CHEST included when derivable).
struct Skeleton2D {
  core::JointArray<Eigen::Vector2d> uv_px = core::zero_joints<Eigen::Vector2d>();  // (distorted) colour image
  core::JointArray<float> confidence{};       // 0 = not found
  float score = 0.0f;                   // the person's score
};

class PoseBackend2D {
 public:
  virtual ~PoseBackend2D() = default;
  virtual std::string name() const = 0;
  // The people in the frame's colour image. Throws InputError when the frame cannot be processed
  // (an empty or wrongly typed colour image).
  virtual std::vector<Skeleton2D> detect(const core::RgbdFrame& frame) = 0;
};

}  // namespace mvskel::tracker::detector
