// Presets and range checks of the simulated 2D backend (docs/detector.md has the table).
#include "mvskel/tracker/detector/simulated_params.hpp"

#include <cmath>
#include <string>

#include "detector/simulated_fields.hpp"
#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector {
namespace {

SimulatedBackendParams perfect() {
  SimulatedBackendParams p;
  p.preset = "perfect";
  p.min_mask_area_px_at_1080p = 0;
  p.person_miss_probability = 0;
  p.min_joints_in_view = 1;
  p.jitter_sigma_fraction = 0;
  p.joint_sigma_factor.fill(1.0);
  p.miss_visible = 0;
  p.miss_self_occluded = 1;  // visible joints only
  p.miss_occluded = 1;
  p.miss_out_of_view = 1;
  p.snap_to_occluder = 0;
  p.swap_arms_probability = p.swap_legs_probability = 0;
  p.confidence_visible = 1;
  p.confidence_error_slope = 0;
  p.confidence_noise = 0;
  p.min_reported_confidence = 0;
  p.emit_chest = true;
  p.false_positives_per_frame = 0;
  return p;
}

// The struct's defaults are the openpose_like figures.
SimulatedBackendParams openpose_like() { return SimulatedBackendParams{}; }

SimulatedBackendParams harsh() {
  SimulatedBackendParams p = openpose_like();
  p.preset = "harsh";
  p.min_mask_area_px_at_1080p = 4000;
  p.person_miss_probability = 0.02;
  p.jitter_sigma_fraction = 0.02;
  p.miss_visible = 0.05;
  p.miss_self_occluded = 0.4;
  p.miss_occluded = 0.6;
  p.snap_to_occluder = 0.5;
  p.snap_search_fraction = 0.25;
  p.swap_arms_probability = 0.06;
  p.swap_legs_probability = 0.08;
  p.confidence_noise = 0.1;
  p.false_positives_per_frame = 0.3;
  return p;
}

}  // namespace

std::optional<SimulatedBackendParams> simulated_backend_preset(std::string_view name) {
  if (name == "perfect") return perfect();
  if (name == "openpose_like") return openpose_like();
  if (name == "harsh") return harsh();
  return std::nullopt;
}

std::vector<std::string> simulated_backend_preset_names() { return {"perfect", "openpose_like", "harsh"}; }

void validate(const SimulatedBackendParams& p) {
  const auto fail = [](const std::string& field, double v, const std::string& why) {
    throw core::InputError("simulated backend: " + field + " = " + std::to_string(v) + " " + why);
  };
  for (const auto& f : detail::kSimDoubleFields) {
    const double v = p.*(f.member);
    if (!std::isfinite(v) || v < f.lo || v > f.hi)
      fail(f.name, v, "is outside [" + std::to_string(f.lo) + ", " + std::to_string(f.hi) + "]");
  }
  using namespace detail;
  for (int j = 0; j < core::kNumJoints; ++j) {
    const double v = p.joint_sigma_factor[j];
    if (!std::isfinite(v) || v < kJointSigmaFactorLo || v > kJointSigmaFactorHi)
      fail("joint_sigma_factor." + std::string(core::joint_name(static_cast<core::Joint>(j))), v,
           "is outside [" + std::to_string(kJointSigmaFactorLo) + ", " + std::to_string(kJointSigmaFactorHi) + "]");
  }
  if (p.min_joints_in_view < kMinJointsInViewLo || p.min_joints_in_view > kMinJointsInViewHi)
    fail("min_joints_in_view", p.min_joints_in_view,
         "is outside [" + std::to_string(kMinJointsInViewLo) + ", " + std::to_string(kMinJointsInViewHi) + "]");
  for (const auto& pair : kSimOrderedPairs)
    if (p.*(pair.lo) > p.*(pair.hi)) fail(pair.lo_name, p.*(pair.lo), std::string("exceeds ") + pair.hi_name);
}

}  // namespace mvskel::tracker::detector
