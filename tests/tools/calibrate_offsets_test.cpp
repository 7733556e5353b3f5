// `mvskel calibrate-offsets` through the built program on scenes/ci_tiny.yaml (0.1 s of it: 3
// captures per camera): it succeeds, writes the `detector: lifting:` snippet
// it documents, the offsets are plausible for a body (the chest well behind the surface the
// camera sees), the file loads back through parse_detector_settings (what the detector reads)
// with the printed values, the same run writes the same bytes, and bad arguments are clear errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "support/cli_run.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;

const std::string kScene = MVSKEL_SOURCE_DIR "/scenes/ci_tiny.yaml";
constexpr const char* kDuration = "0.1";  // 3 frames per camera: seconds of run time, not minutes

using test::CommandResult;
using test::read_text;
using test::run;
using test::shell_arg;

class CalibrateOffsets : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("mvskel_cli_offsets_" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    run_ = new CommandResult(run("calibrate-offsets " + shell_arg(kScene) + " --duration " + kDuration + " -o " +
                             shell_arg(*dir_ / "offsets.yaml")));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete run_;
  }
  void SetUp() override { ASSERT_EQ(run_->exit_code, 0) << run_->output; }

  static fs::path* dir_;
  static CommandResult* run_;
};
fs::path* CalibrateOffsets::dir_ = nullptr;
CommandResult* CalibrateOffsets::run_ = nullptr;

TEST_F(CalibrateOffsets, WritesTheLiftingSnippetItDocuments) {
  EXPECT_NE(run_->output.find("wrote " + (*dir_ / "offsets.yaml").string()), std::string::npos) << run_->output;
  EXPECT_NE(run_->output.find("skeletons matched to ground truth"), std::string::npos) << run_->output;
  const std::string text = read_text(*dir_ / "offsets.yaml");
  EXPECT_EQ(text.rfind("# mvskel calibrate-offsets", 0), 0u) << text;
  EXPECT_NE(text.find("detector:\n  lifting:\n    inward_offsets: true\n    inward_offset_m:\n"), std::string::npos)
      << text;
  for (const auto& e : fs::directory_iterator(*dir_))  // written atomically: no temporary left
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(CalibrateOffsets, TheFileLoadsBackThroughTheDetectorSettingsWithPlausibleOffsets) {
  const fs::path file = *dir_ / "offsets.yaml";
  const YAML::Node root = YAML::LoadFile(file.string());
  const tracker::detector::DetectorSettings s =
      tracker::detector::parse_detector_settings(root["detector"], file.string());
  EXPECT_TRUE(s.lifting.inward_offsets);
  const YAML::Node table = root["detector"]["lifting"]["inward_offset_m"];
  ASSERT_TRUE(table.IsMap());
  // ci_tiny's one person is seen by both cameras: the torso and head joints get samples.
  for (const char* joint : {"head", "neck", "r_shoulder", "l_shoulder", "chest"}) ASSERT_TRUE(table[joint]) << joint;
  for (const auto& kv : table) {
    const core::Joint j = *core::joint_from_name(kv.first.Scalar());
    EXPECT_DOUBLE_EQ(s.lifting.inward_offset_m[core::index(j)], kv.second.as<double>()) << kv.first.Scalar();
    // Inside a body, not on a wall behind it (samples beyond 0.3 m are rejected by default).
    EXPECT_GT(s.lifting.inward_offset_m[core::index(j)], -0.05) << kv.first.Scalar();
    EXPECT_LT(s.lifting.inward_offset_m[core::index(j)], 0.30) << kv.first.Scalar();
  }
  // The chest joint lies a few cm to ~20 cm behind the torso surface the camera sees.
  const double chest = s.lifting.inward_offset_m[core::index(core::Joint::Chest)];
  std::printf("[ offsets ] chest %.4f m, head %.4f m, neck %.4f m\n", chest,
              s.lifting.inward_offset_m[core::index(core::Joint::Head)],
              s.lifting.inward_offset_m[core::index(core::Joint::Neck)]);
  EXPECT_GT(chest, 0.03);
  EXPECT_LT(chest, 0.20);
}

TEST_F(CalibrateOffsets, SameRunSameBytes) {
  const fs::path again = *dir_ / "again.yaml";
  const CommandResult r =
      run("calibrate-offsets " + shell_arg(kScene) + " --duration " + kDuration + " -o " + shell_arg(again));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(again), read_text(*dir_ / "offsets.yaml"));
}

TEST_F(CalibrateOffsets, BadArgumentsAreClearErrors) {
  CommandResult r = run("calibrate-offsets " + shell_arg(*dir_ / "no_scene.yaml"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no_scene.yaml"), std::string::npos) << r.output;

  r = run("calibrate-offsets " + shell_arg(kScene) + " --duration -1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--duration: must be > 0, got -1"), std::string::npos) << r.output;

  r = run("calibrate-offsets " + shell_arg(kScene) + " --duration 0.1 --sensor perfect_kinect");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--sensor: unknown sensor preset 'perfect_kinect'"), std::string::npos) << r.output;

  r = run("calibrate-offsets " + shell_arg(kScene) + " --duration 0.1 --max-offset 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--max-offset"), std::string::npos) << r.output;

  // An output path that is a folder (a missing folder is created, as for every output).
  fs::create_directories(*dir_ / "a_folder");
  r = run("calibrate-offsets " + shell_arg(kScene) + " --duration 0.1 -o " + shell_arg(*dir_ / "a_folder"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find((*dir_ / "a_folder").string()), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mvskel::cli
