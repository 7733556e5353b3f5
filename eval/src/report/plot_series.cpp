#include "mvskel/eval/report/plot_series.hpp"

#include <cmath>
#include <map>

namespace mvskel::eval::report {

std::vector<Series> error_over_time(const std::vector<metrics::PoseSample>& samples,
                                    const std::vector<core::Joint>& joints, bool reprojection) {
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
