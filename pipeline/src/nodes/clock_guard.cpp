#include "mvskel/pipeline/nodes/clock_guard.hpp"

#include <algorithm>
#include <stdexcept>

namespace mvskel::pipeline::nodes {

ClockGuard::ClockGuard(std::size_t cameras, const ClockGuardSettings& settings)
    : settings_(settings), state_(cameras), minima_(cameras) {
  if (!(settings.tolerance_s >= 0.0)) throw std::invalid_argument("ClockGuard: tolerance_s must be >= 0");
  if (!(settings.window_s > 0.0)) throw std::invalid_argument("ClockGuard: window_s must be > 0");
}

std::vector<double> ClockGuard::offsets_not_ahead() const {
  std::vector<double> good;
  for (const CameraClockState& s : state_)
    if (s.seen && s.offset_s >= -settings_.tolerance_s) good.push_back(s.offset_s);
  return good;
}

bool ClockGuard::agrees_within(double within_s) const {
  return !offsets_not_ahead().empty() && typical_latency_s() <= within_s;
}

double ClockGuard::typical_latency_s() const {
  std::vector<double> good = offsets_not_ahead();
  if (good.empty()) return 0.0;
  const auto mid = good.begin() + static_cast<std::ptrdiff_t>((good.size() - 1) / 2);
  std::nth_element(good.begin(), mid, good.end());
  return std::max(0.0, *mid);
}

double ClockGuard::stamp_to_fuse(std::size_t camera, double stamp_s, double arrival_s) {
  CameraClockState& s = state_.at(camera);
  auto& q = minima_[camera];
  const double e = arrival_s - stamp_s;
  while (!q.empty() && q.back().second >= e) q.pop_back();
  q.emplace_back(arrival_s, e);
  while (q.front().first < arrival_s - settings_.window_s) q.pop_front();
  s.seen = true;
  s.offset_s = q.front().second;
  if (e >= -settings_.tolerance_s) return stamp_s;
  // offset_s <= e: the re-stamped detection is never after its arrival less the typical latency.
  const double correction = s.offset_s - typical_latency_s();
  ++s.corrected;
  s.last_correction_s = correction;
  s.max_correction_s = std::min(s.max_correction_s, correction);
  return stamp_s + correction;
}

}  // namespace mvskel::pipeline::nodes
