#pragma once
// Streaming summary statistics of a run's samples (errors, latencies, stage times).
#include <cstdint>
#include <limits>

namespace mvskel::eval::metrics {

// Streaming mean / standard deviation (Welford 1962), numerically stable over millions of
// samples. stddev() is the population value (divide by n, numpy's default ddof = 0): the paper
// does not say which it prints, and on thousands of samples the two agree to 0.1 %.
class RunningStats {
 public:
  void add(double x);
  void merge(const RunningStats& other);  // Chan et al.'s parallel update
  std::int64_t count() const { return n_; }
  double mean() const;                    // NaN when empty
  double variance() const;                // population; NaN when empty
  double stddev() const;
  double min() const;                     // NaN when empty
  double max() const;

 private:
  std::int64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace mvskel::eval::metrics
