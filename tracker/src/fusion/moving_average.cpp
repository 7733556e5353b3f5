#include "mvskel/tracker/fusion/moving_average.hpp"

#include <stdexcept>

namespace mvskel::tracker::fusion {

MovingAverage::MovingAverage(int window) {
  if (window < 1) throw std::invalid_argument("MovingAverage: window must be >= 1");
  ring_.assign(static_cast<std::size_t>(window), Eigen::Vector3d::Zero());
}

void MovingAverage::push(const Eigen::Vector3d& p) {
  ring_[static_cast<std::size_t>(next_)] = p;
  next_ = (next_ + 1) % window();
  if (count_ < window()) ++count_;
}

Eigen::Vector3d MovingAverage::mean() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const int k = window();
  for (int i = 0; i < count_; ++i) sum += ring_[static_cast<std::size_t>((next_ - count_ + i + k) % k)];
  return sum / count_;
}

}  // namespace mvskel::tracker::fusion
