#pragma once
// The paper's baseline (section IV): MAF_k, a joint's position as the mean of its last k world
// observations. Fusion carries one MovingAverage per joint per window on every track, fed with
// exactly the observations the UKF gets, so the two differ only in the filter.
#include <vector>

#include <Eigen/Core>

namespace mvskel::tracker::fusion {

class MovingAverage {
 public:
  explicit MovingAverage(int window = 1);  // allocates its ring once, here

  void push(const Eigen::Vector3d& p_world_m);
  void clear() { count_ = 0; next_ = 0; }
  int window() const { return static_cast<int>(ring_.size()); }
  int count() const { return count_; }  // observations held, <= window
  // The mean of the held observations, summed oldest first (not a running sum, which would drift
  // over hours). Undefined when count() == 0.
  Eigen::Vector3d mean() const;

 private:
  std::vector<Eigen::Vector3d> ring_;
  int count_ = 0;
  int next_ = 0;
};

}  // namespace mvskel::tracker::fusion
