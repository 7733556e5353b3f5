#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {
namespace {

FusionSettings parse(const std::string& text) {
  const YAML::Node root = YAML::Load(text);
  return parse_fusion_settings(root["tracker"], "scene.yaml");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FusionSettings, MissingSectionGivesTheDefaults) {
  const FusionSettings s = parse("duration_s: 3\n");
  EXPECT_EQ(s.late_window_s, FusionSettings{}.late_window_s);
  EXPECT_EQ(s.maf_windows, (std::vector<int>{30, 40}));
  EXPECT_DOUBLE_EQ(s.joint_filter.accel_psd_m2ps3, 10.0);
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
    max_output_sigma_m: 0.3
    left_right_gate_probability: 0.99
    left_right_track_flip_after: 3
    bone_length_sigma_m: 0.05
    bone_length_min_samples: 9
    measurement: position
    noise: {sigma_lateral_m: 0.01, sigma_depth_m: 0.02, lateral_per_m: 0.003, depth_per_m2: 0.004,
            joints: {r_wrist: {sigma_depth_m: 0.05}}, depth_gate_probability: 0.9, bearing_min_confidence: 0.6,
            initial_depth_sigma_m: 0.3}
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
  EXPECT_EQ(s.joint_filter.max_output_sigma_m, 0.3);
  EXPECT_EQ(s.joint_filter.left_right_gate_probability, 0.99);
  EXPECT_EQ(s.joint_filter.left_right_track_flip_after, 3);
  EXPECT_EQ(s.joint_filter.bone_length_sigma_m, 0.05);
  EXPECT_EQ(s.joint_filter.bone_length_min_samples, 9);
  EXPECT_EQ(s.joint_filter.noise.kind, MeasurementKind::Position);
  for (const JointNoise& n : s.joint_filter.noise.joint) {
    EXPECT_EQ(n.sigma_lateral_m, 0.01);
    EXPECT_EQ(n.depth_per_m2, 0.004);
  }
  EXPECT_EQ(s.joint_filter.noise.joint[core::index(core::Joint::RWrist)].sigma_depth_m, 0.05);
  EXPECT_EQ(s.joint_filter.noise.joint[core::index(core::Joint::LWrist)].sigma_depth_m, 0.02);
  EXPECT_EQ(s.joint_filter.noise.depth_gate_probability, 0.9);
  EXPECT_EQ(s.joint_filter.noise.bearing_min_confidence, 0.6);
  EXPECT_EQ(s.joint_filter.noise.initial_depth_sigma_m, 0.3);
  EXPECT_EQ(s.joint_filter.ukf.kappa, 2.0);
  EXPECT_EQ(s.life_cycle.min_valid_joints, 6);
  EXPECT_EQ(s.life_cycle.max_tracks, 12);
  EXPECT_EQ(s.life_cycle.timeout_unvalidated_s, 1.0);
  EXPECT_EQ(s.confidence.sigma_ref_m, 0.1);
}

TEST(FusionSettings, TheDefaultNoiseIsTheFitOfTheCalibrationNamed) {
  const YAML::Node root = YAML::Load("tracker: {}\n");
  const FusionSettings perfect = parse_fusion_settings(root["tracker"], "scene.yaml", "simulated_perfect");
  const FusionSettings openpose_like = parse_fusion_settings(root["tracker"], "scene.yaml", "simulated");
  const auto fitted = MeasurementNoise::fitted_joint_noise("simulated_perfect");
  const int wrist = core::index(core::Joint::RWrist);
  EXPECT_EQ(perfect.joint_filter.noise.joint[wrist].sigma_lateral_m, fitted[wrist].sigma_lateral_m);
  // A perfect 2D detector's bearings are far tighter than an OpenPose-like one's.
  EXPECT_LT(fitted[wrist].sigma_lateral_m, 0.5 * openpose_like.joint_filter.noise.joint[wrist].sigma_lateral_m);
}

TEST(FusionSettings, DefaultsAreTheCompiledInFitAndThePaperPresetIsTheOriginal) {
  const FusionSettings d = parse("tracker: {}\n");
  EXPECT_EQ(d.joint_filter.noise.kind, MeasurementKind::Bearing);
  const auto fitted = MeasurementNoise::fitted_joint_noise("simulated");
  for (int j = 0; j < core::kNumJoints; ++j) {
    EXPECT_EQ(d.joint_filter.noise.joint[j].sigma_lateral_m, fitted[j].sigma_lateral_m);
    EXPECT_EQ(d.joint_filter.noise.joint[j].depth_per_m2, fitted[j].depth_per_m2);
    EXPECT_GT(fitted[j].sigma_lateral_m, 0.0);
    EXPECT_GT(fitted[j].sigma_depth_m, 0.0);
  }
  // The preset applies first, whatever the key order; later keys override it.
  const FusionSettings p = parse("tracker:\n  late_window_s: 0.2\n  preset: paper\n");
  EXPECT_EQ(p.joint_filter.noise.kind, MeasurementKind::Position);
  EXPECT_EQ(p.joint_filter.outlier_gate_probability, 0.0);
  EXPECT_EQ(p.joint_filter.bone_length_sigma_m, 0.0) << "the original has no bone-length prior";
  EXPECT_DOUBLE_EQ(p.joint_filter.accel_psd_m2ps3, 100.0 / 30.0) << "the original's process noise";
  EXPECT_EQ(p.late_window_s, 0.2);
  for (const JointNoise& n : p.joint_filter.noise.joint) {
    EXPECT_EQ(n.sigma_lateral_m, 0.0346);
    EXPECT_EQ(n.sigma_depth_m, 0.0346);
    EXPECT_EQ(n.lateral_per_m, 0.0);
  }
  EXPECT_EQ(error_of("tracker:\n  preset: papers\n"),
            "scene.yaml:2:11: tracker.preset: unknown preset 'papers' (did you mean 'paper'? valid: paper)");
}

TEST(FusionSettings, UnknownKeyIsAnErrorAtItsLineAndColumn) {
  EXPECT_EQ(error_of("tracker:\n  late_window_s: 0.1\n  gate: 3\n"),
            "scene.yaml:3:3: unknown key 'gate' in tracker (valid keys: preset, late_window_s, association, "
            "joint_filter, life_cycle, confidence, maf_windows)");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    noise:\n      sigma_m: 0.1\n"),
            "scene.yaml:4:7: unknown key 'sigma_m' in tracker.joint_filter.noise (valid keys: sigma_lateral_m, "
            "lateral_per_m, sigma_depth_m, depth_per_m2, joints, depth_gate_probability, bearing_min_confidence, "
            "initial_depth_sigma_m)");
  // A near miss gets a suggestion.
  EXPECT_EQ(error_of("tracker:\n  life_cycle:\n    max_track: 3\n"),
            "scene.yaml:3:5: unknown key 'max_track' in tracker.life_cycle (did you mean 'max_tracks'? valid keys: "
            "min_confidence, min_valid_joints, validate_after, timeout_validated_s, timeout_unvalidated_s, "
            "duplicate_radius_m, max_tracks)");
}

TEST(FusionSettings, WrongTypeIsAnErrorAtTheValue) {
  EXPECT_EQ(error_of("tracker:\n  late_window_s: soon\n"), "scene.yaml:2:18: tracker.late_window_s: expected a number, got 'soon'");
  EXPECT_EQ(error_of("tracker:\n  late_window_s: \"0.2\"\n"),
            "scene.yaml:2:18: tracker.late_window_s: expected a number, got the string \"0.2\" (remove the quotes)");
  EXPECT_EQ(error_of("tracker:\n  life_cycle:\n    max_tracks: 2.5\n"),
            "scene.yaml:3:17: tracker.life_cycle.max_tracks: expected an integer, got '2.5'");
  EXPECT_EQ(error_of("tracker:\n  association:\n    log_det_term: 3\n"),
            "scene.yaml:3:19: tracker.association.log_det_term: expected true or false, got '3'");
  // YAML 1.2 booleans only, as everywhere in a scene.
  EXPECT_EQ(error_of("tracker:\n  association:\n    log_det_term: yes\n"),
            "scene.yaml:3:19: tracker.association.log_det_term: expected true or false, got 'yes'");
  EXPECT_EQ(error_of("tracker:\n  association: 3\n"),
            "scene.yaml:2:16: tracker.association: expected a mapping (key: value lines), got '3'");
  EXPECT_EQ(error_of("tracker: [1]\n"), "scene.yaml:1:10: tracker: expected a mapping (key: value lines), got a sequence");
  EXPECT_EQ(error_of("tracker:\n  maf_windows: [30, x]\n"), "scene.yaml:2:21: tracker.maf_windows[1]: expected an integer, got 'x'");
  EXPECT_EQ(error_of("tracker:\n  maf_windows: 30\n"),
            "scene.yaml:2:16: tracker.maf_windows: expected a sequence of integers, got '30'");
}

TEST(FusionSettings, OutOfRangeIsAnError) {
  EXPECT_EQ(error_of("tracker:\n  association:\n    gate_probability: 1.0\n"),
            "scene.yaml:3:23: tracker.association.gate_probability: must be in [0.5, 1), got 1.0");
  EXPECT_EQ(error_of("tracker:\n  association:\n    max_distance_m: 0\n"),
            "scene.yaml:3:21: tracker.association.max_distance_m: must be in (0, 1000], got 0");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    accel_psd_m2ps3: 0\n"),
            "scene.yaml:3:22: tracker.joint_filter.accel_psd_m2ps3: must be in (0, 1e+09], got 0");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    outlier_gate_probability: 1.5\n"),
            "scene.yaml:3:31: tracker.joint_filter.outlier_gate_probability: must be in [0, 1), got 1.5");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    outlier_reset_after: 0\n"),
            "scene.yaml:3:26: tracker.joint_filter.outlier_reset_after: must be in [1, 1000000], got 0");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    max_output_sigma_m: 0\n"),
            "scene.yaml:3:25: tracker.joint_filter.max_output_sigma_m: must be in (0, 1e+09], got 0");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    left_right_gate_probability: 1\n"),
            "scene.yaml:3:34: tracker.joint_filter.left_right_gate_probability: must be in [0, 1), got 1");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    left_right_track_flip_after: 0\n"),
            "scene.yaml:3:34: tracker.joint_filter.left_right_track_flip_after: must be in [1, 1000000], got 0");
  EXPECT_EQ(error_of("tracker:\n  life_cycle:\n    min_valid_joints: 16\n"),
            "scene.yaml:3:23: tracker.life_cycle.min_valid_joints: must be in [1, 15], got 16");
  EXPECT_EQ(error_of("tracker:\n  maf_windows: [30, 30]\n"), "scene.yaml:2:21: tracker.maf_windows[1]: 30 is listed twice");
  EXPECT_EQ(error_of("tracker:\n  maf_windows: [30, 1001]\n"),
            "scene.yaml:2:21: tracker.maf_windows[1]: must be in [1, 1000], got 1001");
  EXPECT_EQ(error_of("tracker:\n  joint_filter:\n    ukf: {alpha: 0.1, kappa: -6}\n"),
            "scene.yaml:3:30: tracker.joint_filter.ukf.kappa: must be in [-5.9, 100], got -6");
  EXPECT_EQ(error_of("tracker:\n  late_window_s: .nan\n"), "scene.yaml:2:18: tracker.late_window_s: expected a finite number, got '.nan'");
}

TEST(FusionSettings, EmptySectionAndEmptyWindowListAreAllowed) {
  EXPECT_EQ(parse("tracker:\n").late_window_s, FusionSettings{}.late_window_s);
  EXPECT_TRUE(parse("tracker:\n  maf_windows: []\n").maf_windows.empty());
}

}  // namespace
}  // namespace mvskel::tracker::fusion
