#pragma once
// The fields of SimulatedBackendParams with their names and ranges, shared by validate() and the
// settings parser so a field's name and limits are written once.
#include "mvskel/core/joints.hpp"
#include "mvskel/tracker/detector/simulated_params.hpp"

namespace mvskel::tracker::detector::detail {

struct SimDoubleField {
  const char* name;
  double SimulatedBackendParams::*member;
  double lo, hi;  // inclusive range
};

inline constexpr double kBig = 1e9;

inline constexpr SimDoubleField kSimDoubleFields[] = {
    {"min_mask_area_px_at_1080p", &SimulatedBackendParams::min_mask_area_px_at_1080p, 0, kBig},
    {"person_miss_probability", &SimulatedBackendParams::person_miss_probability, 0, 1},
    {"jitter_sigma_fraction", &SimulatedBackendParams::jitter_sigma_fraction, 0, 1},
    {"occluded_sigma_factor", &SimulatedBackendParams::occluded_sigma_factor, 0, 100},
    {"self_occluded_sigma_factor", &SimulatedBackendParams::self_occluded_sigma_factor, 0, 100},
    {"out_of_view_sigma_factor", &SimulatedBackendParams::out_of_view_sigma_factor, 0, 100},
    {"miss_visible", &SimulatedBackendParams::miss_visible, 0, 1},
    {"miss_self_occluded", &SimulatedBackendParams::miss_self_occluded, 0, 1},
    {"miss_occluded", &SimulatedBackendParams::miss_occluded, 0, 1},
    {"miss_out_of_view", &SimulatedBackendParams::miss_out_of_view, 0, 1},
    {"snap_to_occluder", &SimulatedBackendParams::snap_to_occluder, 0, 1},
    {"snap_search_fraction", &SimulatedBackendParams::snap_search_fraction, 0, 1},
    {"swap_arms_probability", &SimulatedBackendParams::swap_arms_probability, 0, 1},
    {"swap_legs_probability", &SimulatedBackendParams::swap_legs_probability, 0, 1},
    {"confidence_visible", &SimulatedBackendParams::confidence_visible, 0, 1},
    {"confidence_self_occluded", &SimulatedBackendParams::confidence_self_occluded, 0, 1},
    {"confidence_occluded", &SimulatedBackendParams::confidence_occluded, 0, 1},
    {"confidence_out_of_view", &SimulatedBackendParams::confidence_out_of_view, 0, 1},
    {"confidence_error_slope", &SimulatedBackendParams::confidence_error_slope, 0, 1000},
    {"confidence_noise", &SimulatedBackendParams::confidence_noise, 0, 1},
    {"min_reported_confidence", &SimulatedBackendParams::min_reported_confidence, 0, 1},
    {"false_positives_per_frame", &SimulatedBackendParams::false_positives_per_frame, 0, 20},
    {"ghost_fraction", &SimulatedBackendParams::ghost_fraction, 0, 1},
    {"ghost_offset_fraction", &SimulatedBackendParams::ghost_offset_fraction, 0, 10},
    {"fp_min_height_px_at_1080p", &SimulatedBackendParams::fp_min_height_px_at_1080p, 1, 100000},
    {"fp_max_height_px_at_1080p", &SimulatedBackendParams::fp_max_height_px_at_1080p, 1, 100000},
    {"fp_joint_probability", &SimulatedBackendParams::fp_joint_probability, 0, 1},
    {"fp_confidence_min", &SimulatedBackendParams::fp_confidence_min, 0, 1},
    {"fp_confidence_max", &SimulatedBackendParams::fp_confidence_max, 0, 1},
};

// joint_sigma_factor[j], each joint (inclusive), and min_joints_in_view.
inline constexpr double kJointSigmaFactorLo = 0, kJointSigmaFactorHi = 100;
inline constexpr int kMinJointsInViewLo = 1, kMinJointsInViewHi = core::kNumJoints;

// Pairs of fields that bound an interval: lo <= hi (checked after the ranges above).
struct SimOrderedPair {
  const char* lo_name;
  double SimulatedBackendParams::*lo;
  const char* hi_name;
  double SimulatedBackendParams::*hi;
};

inline constexpr SimOrderedPair kSimOrderedPairs[] = {
    {"fp_min_height_px_at_1080p", &SimulatedBackendParams::fp_min_height_px_at_1080p, "fp_max_height_px_at_1080p",
     &SimulatedBackendParams::fp_max_height_px_at_1080p},
    {"fp_confidence_min", &SimulatedBackendParams::fp_confidence_min, "fp_confidence_max",
     &SimulatedBackendParams::fp_confidence_max},
};

}  // namespace mvskel::tracker::detector::detail
