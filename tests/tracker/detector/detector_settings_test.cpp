// The scene's `detector:` section: defaults, overrides, and errors at file:line:col.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"

namespace mvskel::tracker::detector {
namespace {

DetectorSettings parse(const std::string& text) {
  const YAML::Node root = YAML::Load(text);
  return parse_detector_settings(root["detector"], "scene.yaml");
}

// The error's message starts with `where` (file:line:col) and contains `what`.
void expect_error(const std::string& text, const std::string& where, const std::string& what) {
  try {
    parse(text);
    FAIL() << "accepted:\n" << text;
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(where + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(DetectorSettings, AbsentSectionGivesTheDefaults) {
  const auto s = parse("duration_s: 3\n");
  EXPECT_EQ(s.backend, "simulated");
  EXPECT_EQ(s.simulated.preset, "openpose_like");
  EXPECT_FALSE(s.seed);
  EXPECT_DOUBLE_EQ(s.lifting.epsilon_px_at_1080p, 7.0);
  EXPECT_EQ(s.lifting.window, DepthWindow::Disc);
  EXPECT_DOUBLE_EQ(s.lifting.min_confidence, 0.5);
  EXPECT_DOUBLE_EQ(s.lifting.min_depth_m, 0.001);
  EXPECT_DOUBLE_EQ(s.lifting.max_depth_deviation_m, 0.8);
  EXPECT_EQ(s.lifting.min_valid_joints, 8);
  EXPECT_EQ(s.lifting.chest_rule, ChestRule::AlongSpine);
  // Beyond the paper: the inward offsets are on, at the values fitted for the simulated backend.
  EXPECT_TRUE(s.lifting.inward_offsets);
  EXPECT_FALSE(s.inward_offsets_given);
  EXPECT_EQ(s.lifting.inward_offset_m, DetectorSettings::fitted_lifting("simulated").inward_offset_m);
  EXPECT_GT(s.lifting.inward_offset_m[core::index(core::Joint::Chest)], 0.03);
}

TEST(DetectorSettings, OffsetsAreTheBackendsFittedOnesUnlessTheSceneGivesThem) {
  const auto fitted = parse("duration_s: 3\n");
  // The CNN backends share MoveNet's fit, which is not the simulated backend's.
  const auto movenet = DetectorSettings::fitted_lifting("movenet").inward_offset_m;
  EXPECT_EQ(fitted.lifting_for("cnn").inward_offset_m, movenet);
  EXPECT_EQ(fitted.lifting_for("openpose").inward_offset_m, movenet);
  EXPECT_NE(movenet, DetectorSettings::fitted_lifting("simulated").inward_offset_m);
  const auto given = parse("detector:\n  lifting:\n    inward_offset_m: {head: 0.09}\n");
  EXPECT_TRUE(given.inward_offsets_given);
  const auto lifting = given.lifting_for("movenet");
  EXPECT_DOUBLE_EQ(lifting.inward_offset_m[core::index(core::Joint::Head)], 0.09);
  EXPECT_DOUBLE_EQ(lifting.inward_offset_m[core::index(core::Joint::Chest)], 0.0) << "joints the table omits: none";
}

TEST(DetectorSettings, EachSimulatedPresetHasItsOwnFitAndTheCnnBackendsShareMoveNets) {
  const auto openpose_like = parse("detector: {backend: simulated}\n");
  EXPECT_EQ(openpose_like.calibration(), "simulated");
  const auto perfect = parse("detector:\n  backend: simulated\n  simulated: {preset: perfect}\n");
  EXPECT_EQ(perfect.calibration(), "simulated_perfect");
  EXPECT_EQ(parse("detector:\n  simulated: {preset: harsh}\n").calibration(), "simulated_harsh");
  EXPECT_EQ(perfect.calibration("movenet"), "movenet") << "a backend override leaves the preset aside";
  EXPECT_EQ(parse("detector: {backend: posenet}\n").calibration(), "movenet");
  // The perfect preset's offsets are its own fit, not the openpose_like preset's.
  const auto own = DetectorSettings::fitted_lifting("simulated_perfect").inward_offset_m;
  EXPECT_EQ(perfect.lifting_for("simulated").inward_offset_m, own);
  EXPECT_NE(own, DetectorSettings::fitted_lifting("simulated").inward_offset_m);
  EXPECT_EQ(openpose_like.lifting_for("simulated").inward_offset_m, DetectorSettings::fitted_lifting("simulated").inward_offset_m);
}

TEST(DetectorSettings, TheCnnTilingPicksMoveNetsFitForIt) {
  // PersonCrops (the default) roughly halves MoveNet's pixel error, so its fit is its own.
  EXPECT_EQ(parse("detector: {backend: cnn}\n").calibration(), "movenet");
  EXPECT_EQ(parse("detector: {backend: cnn, cnn: {tiling: person_crops}}\n").calibration(), "movenet");
  const auto full = parse("detector: {backend: cnn, cnn: {tiling: full_frame}}\n");
  EXPECT_EQ(full.calibration(), "movenet_full_frame");
  EXPECT_EQ(parse("detector: {backend: movenet, cnn: {tiling: tiles_2x1}}\n").calibration(), "movenet_full_frame");
  EXPECT_EQ(full.calibration("simulated"), "simulated") << "the simulated backend has no tiling";
  EXPECT_EQ(full.lifting_for("cnn").inward_offset_m, DetectorSettings::fitted_lifting("movenet_full_frame").inward_offset_m);
  EXPECT_NE(DetectorSettings::fitted_lifting("movenet_full_frame").inward_offset_m,
            DetectorSettings::fitted_lifting("movenet").inward_offset_m);
  try {
    (void)parse("detector:\n  backend: cnn\n  cnn: {tiling: quarters}\n").calibration();
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.cnn.tiling"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("quarters"), std::string::npos) << e.what();
  }
}

TEST(DetectorSettings, PresetThenOverridesWhateverTheKeyOrder) {
  const auto s = parse(R"(
detector:
  backend: simulated
  seed: 12
  simulated:
    miss_visible: 0.2
    joint_sigma_factor: {r_wrist: 3.5}
    preset: harsh
    emit_chest: true
    min_joints_in_view: 6
  lifting:
    epsilon_px_at_1080p: 9
    window: square
    min_valid_joints: 5
    chest_rule: off
    inward_offsets: true
    inward_offset_m: {head: 0.09, chest: 0.12}
)");
  EXPECT_EQ(*s.seed, 12u);
  EXPECT_EQ(s.simulated.preset, "harsh");
  EXPECT_DOUBLE_EQ(s.simulated.miss_visible, 0.2);
  EXPECT_DOUBLE_EQ(s.simulated.jitter_sigma_fraction, simulated_backend_preset("harsh")->jitter_sigma_fraction);
  EXPECT_DOUBLE_EQ(s.simulated.joint_sigma_factor[core::index(core::Joint::RWrist)], 3.5);
  EXPECT_DOUBLE_EQ(s.simulated.joint_sigma_factor[core::index(core::Joint::LWrist)], 2.0);
  EXPECT_TRUE(s.simulated.emit_chest);
  EXPECT_EQ(s.simulated.min_joints_in_view, 6);
  EXPECT_DOUBLE_EQ(s.lifting.epsilon_px_at_1080p, 9);
  EXPECT_EQ(s.lifting.window, DepthWindow::Square);
  EXPECT_EQ(s.lifting.min_valid_joints, 5);
  EXPECT_EQ(s.lifting.chest_rule, ChestRule::Off);
  EXPECT_TRUE(s.lifting.inward_offsets);
  EXPECT_DOUBLE_EQ(s.lifting.inward_offset_m[core::index(core::Joint::Head)], 0.09);
  EXPECT_DOUBLE_EQ(s.lifting.inward_offset_m[core::index(core::Joint::Chest)], 0.12);
  EXPECT_DOUBLE_EQ(s.lifting.inward_offset_m[core::index(core::Joint::Neck)], 0.0);
}

TEST(DetectorSettings, CnnSectionIsKeptForItsOwnParser) {
  const auto s = parse("detector:\n  backend: cnn\n  cnn:\n    model: movenet\n");
  EXPECT_EQ(s.backend, "cnn");
  ASSERT_TRUE(s.cnn.IsMap());
  EXPECT_EQ(s.cnn["model"].as<std::string>(), "movenet");
  EXPECT_EQ(s.cnn.Mark().line, 3);  // marks survive, so its parser can point into the scene
}

TEST(DetectorSettings, EachCnnModelCanNameTheBackend) {
  for (const char* b : {"cnn", "movenet", "posenet", "openpose"})
    EXPECT_EQ(parse(std::string("detector:\n  backend: ") + b + "\n").backend, b);
}

TEST(DetectorSettings, UnknownKeysAreErrorsAtTheirPosition) {
  expect_error("detector:\n  backend: simulated\n  lifter: {}\n", "scene.yaml:3:3",
               "unknown key 'lifter' in detector (valid keys: backend, seed, simulated, cnn, lifting)");
  expect_error("detector:\n  simulated:\n    preset: perfect\n    jiter_sigma_fraction: 0.1\n", "scene.yaml:4:5",
               "unknown key 'jiter_sigma_fraction' in detector.simulated (did you mean 'jitter_sigma_fraction'? valid "
               "keys: preset, joint_sigma_factor, min_joints_in_view, emit_chest, min_mask_area_px_at_1080p,");
  expect_error("detector:\n  lifting:\n    epsilon: 7\n", "scene.yaml:3:5",
               "unknown key 'epsilon' in detector.lifting (valid keys: epsilon_px_at_1080p, window,");
  // Joint names are the keys of a joint table.
  expect_error("detector:\n  simulated:\n    joint_sigma_factor: {r_wirst: 2}\n", "scene.yaml:3:26",
               "unknown key 'r_wirst' in detector.simulated.joint_sigma_factor (did you mean 'r_wrist'? valid keys: "
               "head, neck,");
}

TEST(DetectorSettings, WrongTypesAreErrorsAtTheValue) {
  expect_error("detector:\n  simulated:\n    miss_visible: often\n", "scene.yaml:3:19",
               "detector.simulated.miss_visible: expected a number, got 'often'");
  expect_error("detector:\n  simulated:\n    emit_chest: 3\n", "scene.yaml:3:17",
               "detector.simulated.emit_chest: expected true or false, got '3'");
  expect_error("detector:\n  lifting:\n    min_valid_joints: 7.5\n", "scene.yaml:3:23",
               "detector.lifting.min_valid_joints: expected an integer, got '7.5'");
  expect_error("detector:\n  lifting: [1, 2]\n", "scene.yaml:2:12",
               "detector.lifting: expected a mapping (key: value lines), got a sequence");
  expect_error("detector:\n  cnn: movenet\n", "scene.yaml:2:8", "detector.cnn: expected a mapping (key: value lines), got 'movenet'");
  expect_error("detector:\n  seed: -3\n", "scene.yaml:2:9", "detector.seed: expected a non-negative integer, got '-3'");
  expect_error("detector:\n  simulated:\n    miss_visible: .nan\n", "scene.yaml:3:19",
               "detector.simulated.miss_visible: expected a finite number, got '.nan'");
}

TEST(DetectorSettings, ValuesOutOfRangeAreErrorsAtTheValue) {
  expect_error("detector:\n  simulated:\n    miss_visible: 1.5\n", "scene.yaml:3:19",
               "detector.simulated.miss_visible: must be in [0, 1], got 1.5");
  expect_error("detector:\n  simulated:\n    min_joints_in_view: 16\n", "scene.yaml:3:25",
               "detector.simulated.min_joints_in_view: must be in [1, 15], got 16");
  expect_error("detector:\n  simulated:\n    joint_sigma_factor: {head: 101}\n", "scene.yaml:3:32",
               "detector.simulated.joint_sigma_factor.head: must be in [0, 100], got 101");
  // The lifter's own limits (validate(LifterSettings)), at the value that breaks them.
  expect_error("detector:\n  lifting:\n    epsilon_px_at_1080p: 0\n", "scene.yaml:3:26",
               "detector.lifting.epsilon_px_at_1080p: lifting: epsilon_px_at_1080p = 0.000000 is outside (0, 50]");
  expect_error("detector:\n  lifting:\n    inward_offset_m: {head: 2}\n", "scene.yaml:3:29",
               "detector.lifting.inward_offset_m.head: lifting: inward_offset_m.head = 2.000000 is outside [-1, 1]");
  expect_error("detector:\n  lifting:\n    min_valid_joints: 16\n", "scene.yaml:3:23",
               "detector.lifting.min_valid_joints: lifting: min_valid_joints = 16.000000 is outside [0, 15]");
}

TEST(DetectorSettings, BoundsOfAnIntervalAreCheckedWhateverTheKeyOrder) {
  // openpose_like: fp_confidence in [0.2, 0.7]. The lower bound is blamed where the file sets it...
  expect_error("detector:\n  simulated:\n    fp_confidence_min: 0.9\n", "scene.yaml:3:24",
               "detector.simulated.fp_confidence_min: must be <= 0.7 (fp_confidence_max), got 0.9");
  expect_error("detector:\n  simulated:\n    fp_confidence_min: 0.9\n    fp_confidence_max: 0.8\n", "scene.yaml:3:24",
               "detector.simulated.fp_confidence_min: must be <= 0.8 (fp_confidence_max), got 0.9");
  // ... else the upper one.
  expect_error("detector:\n  simulated:\n    fp_confidence_max: 0.1\n", "scene.yaml:3:24",
               "detector.simulated.fp_confidence_max: must be >= 0.2 (fp_confidence_min), got 0.1");
  // Raising both, the lower first: valid once both are read.
  const auto s = parse("detector:\n  simulated:\n    fp_confidence_min: 0.8\n    fp_confidence_max: 0.9\n");
  EXPECT_DOUBLE_EQ(s.simulated.fp_confidence_min, 0.8);
  EXPECT_DOUBLE_EQ(s.simulated.fp_confidence_max, 0.9);
}

TEST(DetectorSettings, UnknownNamesAndDuplicateKeysAreErrors) {
  expect_error("detector:\n  backend: darknet\n", "scene.yaml:2:12",
               "detector.backend: unknown backend 'darknet' (valid: simulated, cnn, movenet, posenet, openpose)");
  expect_error("detector:\n  simulated:\n    preset: great\n", "scene.yaml:3:13",
               "detector.simulated.preset: unknown preset 'great' (valid: perfect, openpose_like, harsh)");
  expect_error("detector:\n  lifting:\n    window: circle\n", "scene.yaml:3:13",
               "detector.lifting.window: unknown window 'circle' (valid: disc, square)");
  expect_error("detector:\n  lifting:\n    min_confidence: 0.3\n    min_confidence: 0.4\n", "scene.yaml:4:5",
               "duplicate key 'min_confidence' in detector.lifting (first at line 3)");
}

}  // namespace
}  // namespace mvskel::tracker::detector
