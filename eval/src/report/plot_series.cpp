#include "mvskel/eval/report/plot_series.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>

namespace mvskel::eval::report {

namespace {
// The time between two outputs: the median step between consecutive stamps at which any of the
// samples has a value (robust to the stretches in which nothing was output); 0 with fewer than two.
double output_period_s(const std::vector<metrics::PoseSample>& samples) {
  std::set<double> stamps;
  for (const metrics::PoseSample& p : samples) stamps.insert(p.stamp_s);
  std::vector<double> steps;
  for (auto it = stamps.begin(); it != stamps.end() && std::next(it) != stamps.end(); ++it)
    steps.push_back(*std::next(it) - *it);
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}
}  // namespace

std::vector<Series> error_over_time(const std::vector<metrics::PoseSample>& samples,
                                    const std::vector<core::Joint>& joints, bool reprojection) {
  // A step longer than this between two values of one joint is a gap (the joint was not output,
  // or not matched, in between): half a period of slack for jittered stamps.
  const double gap_s = 1.5 * output_period_s(samples);
  std::vector<Series> out;
  for (core::Joint j : joints) {
    // Mean over the persons at one stamp; std::map keeps the stamps in time order.
    std::map<double, std::pair<double, int>> by_stamp;
    for (const metrics::PoseSample& p : samples) {
      if (p.joint != j) continue;
      const double v = reprojection ? p.reprojection_px : p.error_mm;
      if (!std::isfinite(v)) continue;
      auto& acc = by_stamp[p.stamp_s];
      acc.first += v;
      ++acc.second;
    }
    Series s;
    s.label = std::string(core::joint_name(j));
    for (const auto& [t, acc] : by_stamp) {
      if (!s.x.empty() && gap_s > 0 && t - s.x.back() > gap_s) {
        s.x.push_back(0.5 * (s.x.back() + t));
        s.y.push_back(std::numeric_limits<double>::quiet_NaN());
      }
      s.x.push_back(t);
      s.y.push_back(acc.first / acc.second);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Series> error_vs_camera_distance(const std::map<std::string, std::vector<metrics::PoseSample>>& by_method) {
  std::vector<Series> out;
  for (const auto& [method, samples] : by_method) {
    Series s;
    s.label = method;
    for (const metrics::PoseSample& p : samples)
      if (std::isfinite(p.nearest_camera_m)) {
        s.x.push_back(p.nearest_camera_m);
        s.y.push_back(p.error_mm);
      }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace mvskel::eval::report
