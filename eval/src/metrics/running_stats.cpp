#include <algorithm>
#include <cmath>

#include "mvskel/eval/metrics/running_stats.hpp"

namespace mvskel::eval::metrics {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

void RunningStats::add(double x) {
  // Welford's update: no catastrophic cancellation, unlike sum / sum-of-squares.
  ++n_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (x - mean_);
  min_ = std::min(min_, x);
  max_ = std::max(max_, x);
}

void RunningStats::merge(const RunningStats& o) {
  if (o.n_ == 0) return;
  if (n_ == 0) {
    *this = o;
    return;
  }
  const double n = static_cast<double>(n_ + o.n_);
  const double delta = o.mean_ - mean_;
  mean_ += delta * static_cast<double>(o.n_) / n;
  m2_ += o.m2_ + delta * delta * static_cast<double>(n_) * static_cast<double>(o.n_) / n;
  n_ += o.n_;
  min_ = std::min(min_, o.min_);
  max_ = std::max(max_, o.max_);
}

double RunningStats::mean() const { return n_ == 0 ? kNaN : mean_; }
double RunningStats::variance() const { return n_ == 0 ? kNaN : std::max(0.0, m2_ / static_cast<double>(n_)); }
double RunningStats::stddev() const { return std::sqrt(variance()); }
double RunningStats::min() const { return n_ == 0 ? kNaN : min_; }
double RunningStats::max() const { return n_ == 0 ? kNaN : max_; }

}  // namespace mvskel::eval::metrics
