#include "sensor/noise_tables.hpp"

#include <cmath>
#include <numbers>

namespace mvskel::sim::detail {

namespace {

// Standard normal CDF through erfc (accurate in both tails).
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// Phi^-1(p) by bisection: slow (60 erfc calls) but robust, and run 2048 times once per process.
double normal_quantile(double p) {
  double lo = -10.0, hi = 10.0;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::array<float, 1u << kNormalBits> build_normal_table() {
  constexpr int n = 1 << kNormalBits;
  std::array<double, n> q{};
  for (int i = 0; i < n / 2; ++i) {
    // Exact antisymmetry q[n-1-i] = -q[i] keeps the mean at zero.
    q[i] = normal_quantile((i + 0.5) / n);
    q[n - 1 - i] = -q[i];
  }
  double sum2 = 0.0;
  for (double v : q) sum2 += v * v;
  // Quantiles under-represent the tails (variance 0.997 for 4096 entries): rescale to exactly 1 so
  // that sigma_z is what the model says.
  const double scale = 1.0 / std::sqrt(sum2 / n);
  std::array<float, n> table{};
  for (int i = 0; i < n; ++i) table[i] = static_cast<float>(q[i] * scale);
  return table;
}

}  // namespace

const std::array<float, 1u << kNormalBits>& normal_table() {
  static const std::array<float, 1u << kNormalBits> table = build_normal_table();
  return table;
}

}  // namespace mvskel::sim::detail
