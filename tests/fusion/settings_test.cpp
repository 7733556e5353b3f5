#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/fusion_settings.hpp"

namespace mvskel {
namespace {

FusionSettings parse(const std::string& text) {
  const YAML::Node root = YAML::Load(text);
  return parse_fusion_settings(root["tracker"], "scene.yaml");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FusionSettings, MissingSectionGivesTheDefaults) {
  const FusionSettings s = parse("duration_s: 3\n");
  EXPECT_EQ(s.late_window_s, FusionSettings{}.late_window_s);
  EXPECT_EQ(s.maf_windows, (std::vector<int>{30, 40}));
  EXPECT_DOUBLE_EQ(s.joint_filter.accel_psd_m2ps3, 100.0 / 30.0);
}

TEST(FusionSettings, ReadsEveryKey) {
  const FusionSettings s = parse(R"(
tracker:
  late_window_s: 0.3
  maf_windows: [10, 20, 30]
  association: {gate_probability: 0.99, max_distance_m: 2, log_det_term: false, confidence_weight: 1.5,
                centroid_sigma_m: 0.2, centroid_accel_psd_m2ps3: 3, centroid_velocity_variance_m2ps2: 2}
  joint_filter:
    accel_psd_m2ps3: 5
    initial_velocity_variance_m2ps2: 0.5
    reset_after_s: 2
    outlier_gate_probability: 0.99
    outlier_reset_after: 7
    noise: {sigma_lateral_m: 0.01, sigma_depth_m: 0.02, lateral_per_m: 0.003, depth_per_m2: 0.004}
    ukf: {alpha: 0.5, beta: 1, kappa: 2}
  life_cycle: {min_confidence: 0.5, min_valid_joints: 6, validate_after: 5, timeout_validated_s: 4,
               timeout_unvalidated_s: 1, duplicate_radius_m: 0.2, max_tracks: 12}
  confidence: {recency_tau_s: 0.25, sigma_ref_m: 0.1}
)");
  EXPECT_EQ(s.late_window_s, 0.3);
  EXPECT_EQ(s.maf_windows, (std::vector<int>{10, 20, 30}));
  EXPECT_EQ(s.association.gate_probability, 0.99);
  EXPECT_EQ(s.association.max_distance_m, 2.0);
  EXPECT_FALSE(s.association.log_det_term);
  EXPECT_EQ(s.association.confidence_weight, 1.5);
  EXPECT_EQ(s.association.centroid_velocity_variance_m2ps2, 2.0);
  EXPECT_EQ(s.joint_filter.accel_psd_m2ps3, 5.0);
  EXPECT_EQ(s.joint_filter.reset_after_s, 2.0);
  EXPECT_EQ(s.joint_filter.outlier_gate_probability, 0.99);
  EXPECT_EQ(s.joint_filter.outlier_reset_after, 7);
  EXPECT_EQ(s.joint_filter.noise.depth_per_m2, 0.004);
  EXPECT_EQ(s.joint_filter.ukf.kappa, 2.0);
  EXPECT_EQ(s.life_cycle.min_valid_joints, 6);
  EXPECT_EQ(s.life_cycle.max_tracks, 12);
  EXPECT_EQ(s.life_cycle.timeout_unvalidated_s, 1.0);
  EXPECT_EQ(s.confidence.sigma_ref_m, 0.1);
}

TEST(FusionSettings, UnknownKeyIsAnErrorAtItsLineAndColumn) {
  EXPECT_EQ(error_of("tracker:\n  late_window_s: 0.1\n  gate: 3\n"),
            "scene.yaml:3:3: unknown key 'gate' in 'tracker' (known: late_window_s, association, joint_filter, "
            "life_cycle, confidence, maf_windows)");
  EXPECT_NE(error_of("tracker:\n  joint_filter:\n    noise:\n      sigma_m: 0.1\n").find("scene.yaml:4:7: unknown key 'sigma_m'"),
            std::string::npos);
}

TEST(FusionSettings, WrongTypeIsAnErrorAtTheValue) {
  EXPECT_EQ(error_of("tracker:\n  late_window_s: soon\n"), "scene.yaml:2:18: 'tracker.late_window_s' must be a number");
  EXPECT_EQ(error_of("tracker:\n  life_cycle:\n    max_tracks: 2.5\n"),
            "scene.yaml:3:17: 'tracker.life_cycle.max_tracks' must be an integer");
  EXPECT_EQ(error_of("tracker:\n  association:\n    log_det_term: 3\n"),
            "scene.yaml:3:19: 'tracker.association.log_det_term' must be true or false");
  EXPECT_EQ(error_of("tracker:\n  association: 3\n"), "scene.yaml:2:16: 'tracker.association' must be a mapping");
  EXPECT_EQ(error_of("tracker:\n  maf_windows: [30, x]\n"), "scene.yaml:2:21: 'tracker.maf_windows' must be a list of integers");
}

TEST(FusionSettings, OutOfRangeIsAnError) {
  EXPECT_EQ(error_of("tracker:\n  association:\n    gate_probability: 1.0\n").substr(0, 16), "scene.yaml:3:23:");
  EXPECT_NE(error_of("tracker:\n  association:\n    gate_probability: 1.0\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("tracker:\n  joint_filter:\n    accel_psd_m2ps3: 0\n").find("scene.yaml:3:22:"), std::string::npos);
  EXPECT_NE(error_of("tracker:\n  joint_filter:\n    outlier_gate_probability: 1.5\n").find("scene.yaml:3:31:"),
            std::string::npos);
  EXPECT_NE(error_of("tracker:\n  joint_filter:\n    outlier_reset_after: 0\n").find("scene.yaml:3:26:"), std::string::npos);
  EXPECT_NE(error_of("tracker:\n  life_cycle:\n    min_valid_joints: 16\n").find("scene.yaml:3:23:"), std::string::npos);
  EXPECT_NE(error_of("tracker:\n  maf_windows: [30, 30]\n").find("scene.yaml:2:21: 'tracker.maf_windows' lists 30 twice"),
            std::string::npos);
  EXPECT_NE(error_of("tracker:\n  joint_filter:\n    ukf: {alpha: 0.1, kappa: -6}\n").find("scene.yaml:3:30: 'tracker.joint_filter.ukf.kappa'"),
            std::string::npos);
}

}  // namespace
}  // namespace mvskel
