#include "mvskel/sim/sensor/camera_clock.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "sensor/noise_tables.hpp"

namespace mvskel::sim::sensor {

namespace {
constexpr double kJitterTruncation = 3.0;  // sigmas

bool capture_before(const Capture& a, const Capture& b) {
  if (a.stamp_s != b.stamp_s) return a.stamp_s < b.stamp_s;
  if (a.camera_index != b.camera_index) return a.camera_index < b.camera_index;
  return a.frame_index < b.frame_index;
}
}  // namespace

CameraClock::CameraClock(const CameraClockParams& params, std::uint64_t scene_seed, int camera_index)
    : params_(params), scene_seed_(scene_seed), camera_index_(camera_index) {
  const auto& p = params_;
  if (!(p.rate_hz > 0.0 && std::isfinite(p.rate_hz)))
    throw core::InputError("clock.rate_hz = " + std::to_string(p.rate_hz) + ": must be > 0");
  if (!(p.jitter_s >= 0.0))
    throw core::InputError("clock.jitter_s = " + std::to_string(p.jitter_s) + ": must be >= 0");
  if (kJitterTruncation * p.jitter_s >= 0.5 / p.rate_hz)
    throw core::InputError("clock.jitter_s = " + std::to_string(p.jitter_s) +
                     ": must be < 1 / (6 rate_hz), or one camera's captures could swap order");
  if (!(p.drop_probability >= 0.0 && p.drop_probability <= 1.0))
    throw core::InputError("clock.drop_probability = " + std::to_string(p.drop_probability) + ": must be in [0, 1]");
  if (!std::isfinite(p.offset_s) || !std::isfinite(p.colour_depth_offset_s))
    throw core::InputError("clock.offset_s / colour_depth_offset_s must be finite");
}

std::optional<Capture> CameraClock::capture(std::uint64_t k, double duration_s) const {
  const auto& p = params_;
  core::Rng rng = core::Rng::stream(scene_seed_, static_cast<std::uint64_t>(camera_index_), k, detail::kTagClock);
  // Draw drop and jitter in a fixed order whatever the parameters, so that switching drops on
  // does not change the jitter of the frames that remain.
  const bool dropped = rng.uniform() < p.drop_probability;
  double n = rng.normal();
  while (std::fabs(n) > kJitterTruncation) n = rng.normal();  // truncated Gaussian by rejection
  if (dropped) return std::nullopt;
  Capture c;
  c.camera_index = camera_index_;
  c.frame_index = k;
  c.stamp_s = static_cast<double>(k) / p.rate_hz + p.offset_s + p.jitter_s * n;
  c.colour_stamp_s = c.stamp_s + p.colour_depth_offset_s;
  const bool inside = c.stamp_s >= 0.0 && c.stamp_s < duration_s && c.colour_stamp_s >= 0.0 &&
                      c.colour_stamp_s < duration_s;
  if (!inside) return std::nullopt;
  return c;
}

std::vector<Capture> CameraClock::schedule(double duration_s) const {
  std::vector<Capture> out;
  if (!(duration_s > 0.0)) return out;
  const auto& p = params_;
  // Beyond k_end no capture can land before duration_s (jitter is bounded by its truncation).
  const double latest = duration_s - p.offset_s + kJitterTruncation * p.jitter_s +
                        std::max(0.0, -p.colour_depth_offset_s);
  const double k_end = std::ceil(std::max(0.0, latest) * p.rate_hz) + 1.0;
  out.reserve(static_cast<std::size_t>(k_end));
  for (std::uint64_t k = 0; static_cast<double>(k) <= k_end; ++k)
    if (auto c = capture(k, duration_s)) out.push_back(*c);
  return out;
}

std::vector<Capture> merge_schedules(const std::vector<std::vector<Capture>>& per_camera) {
  std::vector<Capture> out;
  std::size_t total = 0;
  for (const auto& s : per_camera) total += s.size();
  out.reserve(total);
  for (const auto& s : per_camera) out.insert(out.end(), s.begin(), s.end());
  std::sort(out.begin(), out.end(), capture_before);
  return out;
}

std::vector<Capture> merged_schedule(const std::vector<CameraClock>& clocks, double duration_s) {
  std::vector<std::vector<Capture>> per_camera;
  per_camera.reserve(clocks.size());
  for (const auto& c : clocks) per_camera.push_back(c.schedule(duration_s));
  return merge_schedules(per_camera);
}

}  // namespace mvskel::sim::sensor
