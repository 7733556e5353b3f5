// End to end through the built program: `mvskel render` a few frames of scenes/ci_tiny.yaml, then
// `mvskel detect` the folder and `mvskel fuse` the detections (with the folder's rig.yaml and with
// the scene), and bad input to detect.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/cli_run.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/sim/io/recorder.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kScene = MVSKEL_SOURCE_DIR "/scenes/ci_tiny.yaml";
using test::CommandResult;
using test::read_text;
using test::run;
using test::shell_arg;

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// One render shared by all tests (rendering is the slow part).
class DetectFuse : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("mvskel_cli_detect_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    render_ = new CommandResult(run("render " + shell_arg(kScene) + " -o " + shell_arg(*dir_ / "render") + " --frames 5"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete render_;
  }
  void SetUp() override { ASSERT_EQ(render_->exit_code, 0) << render_->output; }

  static fs::path render_dir() { return *dir_ / "render"; }
  static fs::path path(const std::string& name) { return *dir_ / name; }

  static fs::path* dir_;
  static CommandResult* render_;
};
fs::path* DetectFuse::dir_ = nullptr;
CommandResult* DetectFuse::render_ = nullptr;

TEST_F(DetectFuse, DetectWritesOneDetectionPerCaptureInCaptureOrderWithTheColourStamp) {
  const CommandResult r = run("detect " + shell_arg(render_dir()) + " -o " + shell_arg(path("dets.jsonl")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto entries = sim::io::read_frame_index(render_dir());
  ASSERT_EQ(entries.size(), 10u);  // 2 cameras x 5 frames
  const std::vector<core::Detection> dets = core::io::read_detections(path("dets.jsonl"));
  ASSERT_EQ(dets.size(), entries.size());
  int with_person = 0;
  for (std::size_t i = 0; i < dets.size(); ++i) {
    EXPECT_EQ(dets[i].camera_index, entries[i].camera_index) << i;
    EXPECT_EQ(dets[i].camera_name, entries[i].camera_name) << i;
    EXPECT_EQ(dets[i].frame_index, entries[i].frame_index) << i;
    // The skeletons were found in the colour image: its capture stamp, exactly.
    EXPECT_EQ(dets[i].stamp_s, entries[i].colour_stamp_s) << i;
    with_person += dets[i].skeletons.empty() ? 0 : 1;
    for (const core::DetectedSkeleton& s : dets[i].skeletons)
      for (int j = 0; j < core::kNumJoints; ++j)
        if (s.joints[j].valid) {
          EXPECT_GT(s.joints[j].p_camera_m.z(), 0.5) << "joint in front of the camera";
        }
  }
  // ci_tiny's one person stands in both cameras' view.
  EXPECT_GE(with_person, 8);
}

TEST_F(DetectFuse, TheFolderCalibrationGivesTheSameDetectionsAsTheScene) {
  // DIR/<camera>/calib holds full-resolution intrinsics that detect reads at the QHD size of the
  // colour images; they must be the scene's tracker rig, and the seed the manifest's.
  const CommandResult a = run("detect " + shell_arg(render_dir()) + " -o " + shell_arg(path("from_folder.jsonl")));
  const CommandResult b = run("detect " + shell_arg(render_dir()) + " --scene " + shell_arg(kScene) + " -o " + shell_arg(path("from_scene.jsonl")));
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto x = core::io::read_detections(path("from_folder.jsonl")),
             y = core::io::read_detections(path("from_scene.jsonl"));
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(x[i].skeletons.size(), y[i].skeletons.size()) << i;
    for (std::size_t k = 0; k < x[i].skeletons.size(); ++k)
      for (int j = 0; j < core::kNumJoints; ++j) {
        const core::DetectedJoint &p = x[i].skeletons[k].joints[j], &q = y[i].skeletons[k].joints[j];
        ASSERT_EQ(p.valid, q.valid);
        EXPECT_NEAR(p.uv_px.x(), q.uv_px.x(), 1e-9);
        EXPECT_NEAR(p.uv_px.y(), q.uv_px.y(), 1e-9);
        if (p.valid) {
          EXPECT_NEAR((p.p_camera_m - q.p_camera_m).norm(), 0.0, 1e-9);
        }
      }
  }
}

TEST_F(DetectFuse, FuseAcceptsTheDetectionsWithTheFolderRigOrTheScene) {
  ASSERT_EQ(run("detect " + shell_arg(render_dir()) + " -o " + shell_arg(path("d.jsonl"))).exit_code, 0);
  const std::vector<core::Detection> dets = core::io::read_detections(path("d.jsonl"));
  // --calib is the name for the rig file (an alias of --rig).
  for (const std::string& cameras : {"--rig " + shell_arg(render_dir() / "rig.yaml"),
                                     "--calib " + shell_arg(render_dir() / "rig.yaml"), "--scene " + shell_arg(kScene)}) {
    const CommandResult r = run("fuse " + shell_arg(path("d.jsonl")) + " " + cameras + " -o " + shell_arg(path("tracks.jsonl")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<core::io::TrackFrame> frames = core::io::read_tracks(path("tracks.jsonl"));
    ASSERT_EQ(frames.size(), dets.size()) << cameras;  // one line per applied detection
    for (std::size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(frames[i].stamp_s, dets[i].stamp_s);
      EXPECT_EQ(frames[i].camera_index, dets[i].camera_index);
    }
    EXPECT_FALSE(frames.back().tracks.empty()) << "the person is tracked";
    fs::remove(path("tracks.jsonl"));
  }
}

TEST_F(DetectFuse, AMissingFolderIsExitCodeTwoWithOneLineNamingIt) {
  const fs::path missing = path("no_such_render");
  const CommandResult r = run("detect " + shell_arg(missing) + " -o " + shell_arg(path("x.jsonl")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(missing.string()));
  EXPECT_EQ(last_line(r.output), r.output.substr(0, r.output.size() - 1)) << "one line";
  EXPECT_FALSE(fs::exists(path("x.jsonl")));
}

TEST_F(DetectFuse, ACorruptFrameIndexIsExitCodeTwoNamingFileAndLine) {
  const fs::path bad = path("corrupt_index");
  fs::copy(render_dir(), bad, fs::copy_options::recursive);
  std::string index = read_text(bad / "frames.jsonl");
  index.insert(index.find('\n') + 1, "{\"camera_index\": 0, \"frame\n");  // line 2 cut short
  std::ofstream(bad / "frames.jsonl") << index;
  const CommandResult r = run("detect " + shell_arg(bad) + " -o " + shell_arg(path("y.jsonl")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr((bad / "frames.jsonl").string() + ":2"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(path("y.jsonl"))) << "nothing written on error";
}

TEST_F(DetectFuse, GroundTruthOutOfStepWithTheIndexIsExitCodeTwoNamingTheLine) {
  const fs::path bad = path("truth_out_of_step");
  fs::copy(render_dir(), bad, fs::copy_options::recursive);
  std::string truth = read_text(bad / "ground_truth.jsonl");
  truth.erase(0, truth.find('\n') + 1);  // first capture's truth missing: every line is one early
  std::ofstream(bad / "ground_truth.jsonl") << truth;
  const CommandResult r = run("detect " + shell_arg(bad) + " -o " + shell_arg(path("z.jsonl")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(last_line(r.output), HasSubstr((bad / "ground_truth.jsonl").string() + ":1"));
  EXPECT_FALSE(fs::exists(path("z.jsonl")));
  // The CNN backend does not need the ground truth, so that folder would still be usable by it;
  // fuse without --rig or --scene is refused.
  const CommandResult f = run("fuse " + shell_arg(bad / "frames.jsonl") + " -o " + shell_arg(path("t.jsonl")));
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr("--rig or --scene"));
}

}  // namespace
}  // namespace mvskel::cli
