// The built `mvskel check` program: exit code 2 and one error line on a bad scene, a summary and
// exit code 0 on a good one.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "mvskel/core/io/read_file.hpp"
#include "mvskel/sim/memory_estimate.hpp"
#include "sim/scene/scene_test_util.hpp"

namespace mvskel::cli {
namespace {

const std::filesystem::path kBinary = std::filesystem::path(MVSKEL_BINARY_DIR) / "bin" / "mvskel";

struct CheckRun {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  return core::io::read_file(p).value_or("");
}

CheckRun run_check(const std::filesystem::path& scene) {
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                    ("mvskel_check_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  const std::string cmd = "'" + kBinary.string() + "' check '" + scene.string() + "' >'" + (tmp / "out").string() +
                          "' 2>'" + (tmp / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  CheckRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(tmp / "out");
  r.err = slurp(tmp / "err");
  std::filesystem::remove_all(tmp);
  return r;
}

class CheckCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kBinary)) GTEST_SKIP() << kBinary << " is not built (cmake --build build --target mvskel)";
  }
};

TEST_F(CheckCli, BadSceneExitsWithTwoAndOneErrorLine) {
  const std::filesystem::path scene = sim::scene::test::fixtures_dir() / "bad_rate.yaml";
  const CheckRun r = run_check(scene);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "mvskel: " + scene.string() + ":5:22: cameras[0].clock.rate_hz: must be in (0, 1000], got 0\n");
}

TEST_F(CheckCli, MissingSceneFileExitsWithTwo) {
  const CheckRun r = run_check(sim::scene::test::fixtures_dir() / "no_such_scene.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_scene.yaml: cannot open the file"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

// The fixture scene relative_paths.yaml, written into `dir` with its paths made absolute and its
// person on `rig` (a real rig map: check builds the people).
std::filesystem::path fixture_scene_in(const std::filesystem::path& dir, const std::filesystem::path& rig,
                                       const std::string& name, const std::string& extra = "") {
  std::string text = slurp(sim::scene::test::fixtures_dir() / "relative_paths.yaml");
  text = std::regex_replace(text, std::regex("calibration: \\.\\./"),
                            "calibration: " + (sim::scene::test::fixtures_dir() / "..").string() + "/");
  text = std::regex_replace(text, std::regex("rig_map: rigs/test_rig.yaml"), "rig_map: " + rig.string());
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text << extra;
  return dir / name;
}

const std::filesystem::path kCmuRig = std::filesystem::path(MVSKEL_SOURCE_DIR) / "scenes" / "rigs" / "cmu_bvh.yaml";

std::filesystem::path scratch_dir() {
  return std::filesystem::temp_directory_path() / ("mvskel_check_scenes_" + std::to_string(::getpid()));
}

TEST_F(CheckCli, GoodScenePrintsTheSummary) {
  const CheckRun r = run_check(fixture_scene_in(scratch_dir(), kCmuRig, "good.yaml"));
  std::filesystem::remove_all(scratch_dir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("cameras (1):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unit"), std::string::npos);
  EXPECT_NE(r.out.find("1920x1080"), std::string::npos);
  EXPECT_NE(r.out.find("people (1):"), std::string::npos);
  EXPECT_NE(r.out.find("(22.9 s, 2752 frames at 120 Hz)"), std::string::npos) << r.out;  // 01_01.bvh's header
  EXPECT_NE(r.out.find("coverage of the floor"), std::string::npos);
  EXPECT_NE(r.out.find("\nOK\n"), std::string::npos);
}

// What a run reads first is checked too: the tracker: and detector: sections, and each person's
// rig map (here one that maps a bone the clip lacks).
TEST_F(CheckCli, TrackerDetectorSectionsAndRigMapsAreChecked) {
  const std::filesystem::path dir = scratch_dir();
  CheckRun r = run_check(fixture_scene_in(dir, kCmuRig, "tracker.yaml", "tracker:\n  joint_filter: {max_output_sigma: 0.2}\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tracker.yaml:11:18: unknown key 'max_output_sigma'"), std::string::npos) << r.err;
  r = run_check(fixture_scene_in(dir, kCmuRig, "detector.yaml", "detector:\n  backend: openpos\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("detector.yaml:11:12:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("openpos"), std::string::npos) << r.err;
  std::string rig = slurp(kCmuRig);
  const auto at = rig.find("RightForeArm");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(dir / "broken_rig.yaml") << rig.replace(at, 12, "RightForeArmX");
  r = run_check(fixture_scene_in(dir, dir / "broken_rig.yaml", "rig.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("RightForeArmX"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

// A render's expected memory is printed, and a warning goes to stderr exactly when it exceeds this
// machine's (exit code 0 either way: the scene is valid). Six 8192x8192 colour cameras with
// distinct intrinsics need over 33 GB of renderer buffers per worker (docs/renderer.md, "Memory").
TEST_F(CheckCli, WarnsWhenARenderNeedsMoreMemoryThanTheMachine) {
  std::string text = "duration_s: 1\ncameras:\n";
  for (int i = 0; i < 6; ++i)
    text += "  - name: C" + std::to_string(i) + "\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n" +
            "    model:\n      colour: {width_px: 8192, height_px: 8192, fx_px: " + std::to_string(4000 + i) +
            ", fy_px: 4000, cx_px: 4096, cy_px: 4096}\n" +
            "      depth: {width_px: 512, height_px: 424, fx_px: 365.456, fy_px: 365.456, cx_px: 254.878, "
            "cy_px: 205.395}\n";
  const std::filesystem::path dir = scratch_dir();
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "huge.yaml") << text;
  const CheckRun r = run_check(dir / "huge.yaml");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("memory of a render:"), std::string::npos) << r.out;
  const std::uint64_t need = sim::estimate_memory(sim::scene::test::parse(text), 0, 0).total_bytes();
  EXPECT_GT(need, 33ull * 1000 * 1000 * 1000);
  EXPECT_EQ(r.err.find("warning: ") != std::string::npos, need > sim::physical_memory_bytes()) << r.err;
}

// The room check: scenes/default.yaml keeps its people inside the walls; with P0 placed where a
// heading-0 walk of CMU 01_01 takes it through the +x wall, check still passes (exit 0) but warns,
// naming the person and the instant.
TEST_F(CheckCli, WarnsWhenAPersonsPathLeavesTheRoom) {
  const std::filesystem::path scenes = std::filesystem::path(MVSKEL_SOURCE_DIR) / "scenes";
  CheckRun r = run_check(scenes / "default.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("leaves the room"), std::string::npos) << r.out;

  std::string text = slurp(scenes / "default.yaml");
  text = std::regex_replace(text, std::regex("rig_map: rigs/"), "rig_map: " + (scenes / "rigs").string() + "/");
  const std::string placed = "placement: {xy_m: [-1.9, 1.1], heading_deg: 0}";
  const auto at = text.find(placed);
  ASSERT_NE(at, std::string::npos) << "scenes/default.yaml's P0 placement changed: update this test";
  text.replace(at, placed.size(), "placement: {xy_m: [-1.0, 1.85], heading_deg: 0}");
  const std::filesystem::path dir = scratch_dir();
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "through_wall.yaml") << text;
  r = run_check(dir / "through_wall.yaml");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("warning: P0 leaves the room at t = "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("warning: P1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nOK\n"), std::string::npos);
}

}  // namespace
}  // namespace mvskel::cli
