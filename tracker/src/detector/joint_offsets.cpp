// Estimation of the per-joint inward offsets (beyond the paper; see joint_offsets.hpp).
#include "mvskel/tracker/detector/joint_offsets.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector {

JointOffsetAccumulator::JointOffsetAccumulator(double max_abs_offset_m) : max_abs_offset_m_(max_abs_offset_m) {
  if (!(max_abs_offset_m > 0)) throw core::InputError("joint offsets: max_abs_offset_m must be > 0");
}

void JointOffsetAccumulator::add(core::Joint joint, const Eigen::Vector3d& p_lifted, const Eigen::Vector3d& p_true) {
  const int j = core::index(joint);
  const double range = p_lifted.norm();
  if (!(range > 0) || !p_true.allFinite()) {
    ++rejected_[j];
    return;
  }
  // Along the viewing ray through the lifted point: the component the lifter can correct.
  const double d = (p_true - p_lifted).dot(p_lifted) / range;
  if (!(std::abs(d) <= max_abs_offset_m_)) {
    ++rejected_[j];
    return;
  }
  const double delta = d - mean_[j];
  ++n_[j];
  mean_[j] += delta / n_[j];
  m2_[j] += delta * (d - mean_[j]);
}

const core::PersonView* matched_person(const core::DetectedSkeleton& sk, const core::FrameTruth& truth,
                                       double max_match_px) {
  const core::PersonView* best = nullptr;
  double best_px = max_match_px;
  for (const core::PersonView& person : truth.people) {
    double sum = 0;
    int n = 0;
    for (int j = 0; j < core::kNumJoints; ++j) {
      if (!sk.joints[j].valid) continue;
      sum += (sk.joints[j].uv_px - person.uv_colour_px[j]).norm();
      ++n;
    }
    if (n > 0 && sum / n < best_px) {
      best_px = sum / n;
      best = &person;
    }
  }
  return best;
}

int JointOffsetAccumulator::add(const core::Detection& detection, const core::FrameTruth& truth, double max_match_px) {
  if (detection.camera_index != truth.camera_index || detection.frame_index != truth.frame_index)
    throw core::InputError("joint offsets: detection of camera " + std::to_string(detection.camera_index) + " frame " +
                     std::to_string(detection.frame_index) + " paired with ground truth of camera " +
                     std::to_string(truth.camera_index) + " frame " + std::to_string(truth.frame_index));
  int matched = 0;
  for (const core::DetectedSkeleton& sk : detection.skeletons) {
    const core::PersonView* best = matched_person(sk, truth, max_match_px);
    if (!best) continue;
    ++matched;
    for (int j = 0; j < core::kNumJoints; ++j)
      if (sk.joints[j].valid) add(static_cast<core::Joint>(j), sk.joints[j].p_camera_m, best->p_colour_m[j]);
  }
  return matched;
}

JointOffsetEstimate JointOffsetAccumulator::estimate() const {
  JointOffsetEstimate e;
  for (int j = 0; j < core::kNumJoints; ++j) {
    e.samples[j] = n_[j];
    e.rejected[j] = rejected_[j];
    e.offset_m[j] = n_[j] > 0 ? mean_[j] : 0.0;
    e.std_m[j] = n_[j] > 1 ? std::sqrt(m2_[j] / (n_[j] - 1)) : 0.0;
  }
  return e;
}

JointOffsetEstimate estimate_joint_offsets(const std::vector<JointOffsetSample>& samples, double max_abs_offset_m) {
  JointOffsetAccumulator acc(max_abs_offset_m);
  for (const auto& s : samples) acc.add(s.joint, s.p_lifted_camera_m, s.p_true_camera_m);
  return acc.estimate();
}

}  // namespace mvskel::tracker::detector
