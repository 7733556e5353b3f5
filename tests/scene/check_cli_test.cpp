// The built `mvskel check` program: exit code 2 and one error line on a bad scene, a summary and
// exit code 0 on a good one.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "mvskel/core/read_file.hpp"
#include "scene/scene_test_util.hpp"

namespace mvskel::sim {
namespace {

const std::filesystem::path kBinary = std::filesystem::path(MVSKEL_BINARY_DIR) / "bin" / "mvskel";

struct CheckRun {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  return read_file(p).value_or("");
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
  const std::filesystem::path scene = test::fixtures_dir() / "bad_rate.yaml";
  const CheckRun r = run_check(scene);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "mvskel: " + scene.string() + ":5:22: cameras[0].clock.rate_hz: must be in (0, 1000], got 0\n");
}

TEST_F(CheckCli, MissingSceneFileExitsWithTwo) {
  const CheckRun r = run_check(test::fixtures_dir() / "no_such_scene.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_scene.yaml: cannot open the file"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST_F(CheckCli, GoodScenePrintsTheSummary) {
  const CheckRun r = run_check(test::fixtures_dir() / "relative_paths.yaml");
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

}  // namespace
}  // namespace mvskel::sim
