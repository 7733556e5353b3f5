// Nothing passes silently and nothing is left half-done, through the built program: check refuses
// what render would, a failing render leaves nothing, a render never mixes with an earlier one,
// bad command-line values are one line and exit code 2, one bad stamp does not cost the other
// cameras their data, and fuse and detect ended by SIGINT leave no hidden temporary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/pipeline/child_process.hpp"
#include "support/cli_run.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test::CommandResult;
using test::read_text;
using test::run;
using test::shell_arg;

const std::string kScene = MVSKEL_SOURCE_DIR "/scenes/ci_tiny.yaml";
const fs::path kUnit = fs::path(MVSKEL_FIXTURES_DIR) / "iai_kinect2" / "001530565347";

std::size_t lines_of(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> hidden_temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const std::string& f : files_under(dir))
    if (fs::path(f).filename().string().find(".tmp") != std::string::npos) out.push_back(f);
  return out;
}

// One render of ci_tiny (2 cameras x 30 frames) and its 60 detections, shared by the tests.
class Reliability : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("mvskel_reliability_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    setup_ = new CommandResult(run("render " + shell_arg(kScene) + " -o " + shell_arg(*dir_ / "render") + " --frames 30"));
    if (setup_->exit_code == 0)
      *setup_ = run("detect " + shell_arg(*dir_ / "render") + " -o " + shell_arg(*dir_ / "detections.jsonl"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete setup_;
  }
  void SetUp() override { ASSERT_EQ(setup_->exit_code, 0) << setup_->output; }

  static fs::path path(const std::string& name) { return *dir_ / name; }
  static fs::path render_dir() { return *dir_ / "render"; }
  static std::vector<std::string> detection_lines() {
    std::vector<std::string> lines;
    std::istringstream in(read_text(path("detections.jsonl")));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
  static void write_lines(const fs::path& file, const std::vector<std::string>& lines) {
    std::ofstream out(file);
    for (const std::string& l : lines) out << l << "\n";
  }
  // ci_tiny with its first camera's `model:` replaced, in a folder of its own.
  static fs::path scene_with(const std::string& name, const std::string& camera_name, const std::string& model) {
    std::string text = read_text(kScene);
    text.replace(text.find("rigs/cmu_bvh.yaml"), 17, MVSKEL_SOURCE_DIR "/scenes/rigs/cmu_bvh.yaml");
    text.replace(text.find("name: C0"), 8, "name: " + camera_name + (model.empty() ? "" : "\n    model: " + model));
    const fs::path file = path(name + ".yaml");
    std::ofstream(file) << text;
    return file;
  }

  static fs::path* dir_;
  static CommandResult* setup_;
};
fs::path* Reliability::dir_ = nullptr;
CommandResult* Reliability::setup_ = nullptr;

// Every scene render refuses, check refuses too, with the same one line and exit code 2; and the
// render touches nothing (its checks run before the folder is created).
TEST_F(Reliability, CheckRefusesWhatRenderRefuses) {
  struct Case {
    std::string name, camera, model, error;
  };
  const fs::path nan_pose = path("unit_nan_pose"), nan_shift = path("unit_nan_shift"), huge_shift = path("unit_huge_shift");
  for (const fs::path& unit : {nan_pose, nan_shift, huge_shift}) fs::copy(kUnit, unit);
  const auto edit = [](const fs::path& file, const std::string& from, const std::string& to) {
    std::string text = read_text(file);
    text.replace(text.find(from), from.size(), to);
    std::ofstream(file) << text;
  };
  edit(nan_pose / "calib_pose.yaml", "-5.0322817050817453e-02", ".Nan");
  edit(nan_shift / "calib_depth.yaml", "-2.3750166734104035e+01", ".Nan");
  edit(huge_shift / "calib_depth.yaml", "-2.3750166734104035e+01", "1e300");
  const Case cases[] = {
      {"nan_pose", "C0", "{calibration: " + nan_pose.string() + "}", "translation.data[0]: expected a finite number, got '.Nan'"},
      {"nan_shift", "C0", "{calibration: " + nan_shift.string() + "}", "depthShift: expected a finite number, got '.Nan'"},
      {"huge_shift", "C0", "{calibration: " + huge_shift.string() + "}", "depthShift: must be in [-1000, 1000] mm"},
      {"long_name", std::string(300, 'C'), "", "cameras[0].name: name of 300 characters is longer than 64"},
      {"file_name", "frames.jsonl", "", "camera name 'frames.jsonl' is the name of a file of a rendered folder"},
  };
  for (const Case& c : cases) {
    const fs::path scene = scene_with(c.name, c.camera, c.model);
    const CommandResult check = run("check " + shell_arg(scene));
    EXPECT_EQ(check.exit_code, 2) << c.name << ": " << check.output;
    EXPECT_THAT(check.output, HasSubstr(c.error)) << c.name;
    EXPECT_EQ(lines_of(check.output), 1u) << check.output;
    const fs::path out = path("render_" + c.name);
    const CommandResult render = run("render " + shell_arg(scene) + " -o " + shell_arg(out) + " --frames 1");
    EXPECT_EQ(render.exit_code, 2) << c.name << ": " << render.output;
    EXPECT_EQ(render.output, check.output) << c.name;
    EXPECT_FALSE(fs::exists(out)) << c.name << " left " << ::testing::PrintToString(files_under(out));
  }
}

// A render that fails after it started writing (here: its index cannot be created, because a
// folder of that name is in the way) removes what it wrote, and only that.
TEST_F(Reliability, AFailingRenderLeavesNothingPartial) {
  const fs::path out = path("render_fails");
  fs::create_directories(out / "frames.jsonl" / "mine");
  const CommandResult r = run("render " + shell_arg(kScene) + " -o " + shell_arg(out) + " --frames 1 --overwrite");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cannot create the index files"));
  EXPECT_EQ(files_under(out), (std::vector<std::string>{"frames.jsonl", "frames.jsonl/mine"}))
      << "no rig.yaml, no C0/calib: " << r.output;
}

// A second render into a folder is refused unless --overwrite, which removes the earlier render's
// files (frames beyond the new run's, a killed run's temporaries) and keeps everything else.
TEST_F(Reliability, RenderingIntoAFolderWithAnEarlierRenderNeedsOverwrite) {
  const fs::path out = path("render_twice");
  ASSERT_EQ(run("render " + shell_arg(kScene) + " -o " + shell_arg(out) + " --frames 3").exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "C0" / "colour" / "000002.png"));
  const CommandResult again = run("render " + shell_arg(kScene) + " -o " + shell_arg(out) + " --frames 1");
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_THAT(again.output, HasSubstr("the output folder is not empty"));
  EXPECT_THAT(again.output, HasSubstr("--overwrite"));
  EXPECT_EQ(lines_of(again.output), 1u);
  ASSERT_TRUE(fs::exists(out / "manifest.json")) << "a refused render changes nothing";

  std::ofstream(out / "notes.txt") << "mine";
  std::ofstream(out / "C0" / "colour" / "notes.txt") << "mine too";
  std::ofstream(out / "C0" / "colour" / ".000007.tmp999_3.png") << "a killed run's";
  const CommandResult over = run("render " + shell_arg(kScene) + " -o " + shell_arg(out) + " --frames 1 --overwrite");
  ASSERT_EQ(over.exit_code, 0) << over.output;
  EXPECT_EQ(files_under(out / "C0" / "colour"), (std::vector<std::string>{"000000.png", "notes.txt"}));
  EXPECT_EQ(read_text(out / "notes.txt"), "mine");
  EXPECT_EQ(lines_of(read_text(out / "frames.jsonl")), 2u);
  EXPECT_TRUE(hidden_temporaries(out).empty()) << ::testing::PrintToString(hidden_temporaries(out));
}

TEST_F(Reliability, EveryBadCommandLineValueIsOneLineAndExitCodeTwo) {
  const std::string dets = shell_arg(path("detections.jsonl")), rig = shell_arg(render_dir() / "rig.yaml");
  const std::pair<std::string, std::string> cases[] = {
      {"render " + shell_arg(kScene) + " -o x --duration 0", "--duration: must be > 0, got 0"},
      {"render " + shell_arg(kScene) + " -o x --duration 1e9", "--duration: must be <= 3600"},
      {"render " + shell_arg(kScene) + " -o x --duration 3601", "--duration: must be <= 3600"},
      {"bench " + shell_arg(kScene) + " --duration 1e9", "--duration: must be <= 3600"},
      {"paper-table --duration 3601", "--duration: must be <= 3600"},
      {"calibrate-offsets " + shell_arg(kScene) + " --duration 3601", "--duration: must be <= 3600"},
      {"fuse " + dets + " --rig " + rig + " -o x.jsonl --rate-hz 1e300", "--rate-hz: must be <= 1000"},
      {"pose " + shell_arg(kScene) + " --at nan", "--at: expected a finite number, got 'nan'"},
      {"sweep " + shell_arg(MVSKEL_SOURCE_DIR "/scenes/sweeps/noise_vs_cameras.yaml") + " --check -j 100000", "must be <= 256"},
      {"render " + shell_arg(kScene) + " -o x --frames 99999999999", "--frames"},
      {"render " + shell_arg(kScene) + " -o x --no-such-option", "--no-such-option"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << args;
    EXPECT_EQ(lines_of(r.output), 1u) << args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists("x")) << "no render started";
}

// One detection stamped 5 s ahead would make the fusion drop the others as late (29 of these 60):
// it is quarantined and reported, and the others give exactly the tracks of the file without it.
TEST_F(Reliability, OneStampFarAheadIsQuarantinedWithoutCostingTheOthers) {
  std::vector<std::string> lines = detection_lines();
  ASSERT_EQ(lines.size(), 60u);
  nlohmann::ordered_json bad = nlohmann::ordered_json::parse(lines[30]);
  bad["stamp_s"] = bad["stamp_s"].get<double>() + 5.0;
  std::vector<std::string> with_bad = lines;
  with_bad[30] = bad.dump();
  std::vector<std::string> without = lines;
  without.erase(without.begin() + 30);
  write_lines(path("bad_stamp.jsonl"), with_bad);
  write_lines(path("without.jsonl"), without);
  const std::string rig = " --rig " + shell_arg(render_dir() / "rig.yaml");
  const CommandResult r = run("fuse " + shell_arg(path("bad_stamp.jsonl")) + rig + " -o " + shell_arg(path("t_bad.jsonl")));
  const CommandResult w = run("fuse " + shell_arg(path("without.jsonl")) + rig + " -o " + shell_arg(path("t_without.jsonl")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(w.exit_code, 0) << w.output;
  EXPECT_THAT(r.output, HasSubstr("camera 0 (C0): 1 detection quarantined"));
  EXPECT_THAT(r.output, HasSubstr(path("bad_stamp.jsonl").string() + ":31: stamp"));
  EXPECT_THAT(r.output, HasSubstr("59 detections applied, 0 dropped as late, 1 quarantined"));
  EXPECT_EQ(read_text(path("t_bad.jsonl")), read_text(path("t_without.jsonl")));

  // The whole stream jumping ahead (a pause in a recording) is not a bad stamp.
  std::vector<std::string> jump = lines;
  for (std::size_t i = 30; i < jump.size(); ++i) {
    nlohmann::ordered_json d = nlohmann::ordered_json::parse(jump[i]);
    d["stamp_s"] = d["stamp_s"].get<double>() + 10.0;
    jump[i] = d.dump();
  }
  write_lines(path("jump.jsonl"), jump);
  const CommandResult j = run("fuse " + shell_arg(path("jump.jsonl")) + rig + " -o " + shell_arg(path("t_jump.jsonl")));
  ASSERT_EQ(j.exit_code, 0) << j.output;
  EXPECT_THAT(j.output, HasSubstr("60 detections applied, 0 dropped as late, 0 quarantined"));
}

// Starts `mvskel ARGS` with its output into `log`; the test then feeds it through a FIFO.
pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv{test::kMvskelBinary};
  argv.insert(argv.end(), args.begin(), args.end());
  return pipeline::spawn_logged(argv, log);
}

// Waits (bounded: up to a minute, not a timing check) until `dir` holds a hidden temporary.
bool wait_for_temporary(const fs::path& dir) {
  for (int i = 0; i < 1200; ++i) {
    if (!hidden_temporaries(dir).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

// SIGINT to a process blocked on its input with an output half-written: it ends by the signal,
// and neither the output nor its temporary is there.
void expect_clean_interrupt(pid_t pid, const fs::path& out_dir, const fs::path& output, int feed_fd) {
  const bool started = wait_for_temporary(out_dir);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(feed_fd);
  ASSERT_TRUE(started) << "the command never opened its output";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << "status " << status;
  EXPECT_TRUE(hidden_temporaries(out_dir).empty()) << ::testing::PrintToString(hidden_temporaries(out_dir));
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(Reliability, FuseInterruptedLeavesNoTemporary) {
  const fs::path dir = path("fuse_interrupted");
  fs::create_directories(dir / "out");
  ASSERT_EQ(::mkfifo((dir / "stream").c_str(), 0600), 0);
  const pid_t pid = start({"fuse", (dir / "stream").string(), "--rig", (render_dir() / "rig.yaml").string(), "-o",
                           (dir / "out" / "tracks.jsonl").string()},
                          dir / "log");
  ASSERT_GT(pid, 0);
  const int fd = ::open((dir / "stream").c_str(), O_WRONLY);  // waits for fuse to open it
  ASSERT_GE(fd, 0);
  const std::vector<std::string> lines = detection_lines();
  for (std::size_t i = 0; i < 10; ++i) ASSERT_GT(::write(fd, (lines[i] + "\n").data(), lines[i].size() + 1), 0);
  expect_clean_interrupt(pid, dir / "out", dir / "out" / "tracks.jsonl", fd);
}

TEST_F(Reliability, DetectInterruptedLeavesNoTemporary) {
  // The folder's ground truth through a FIFO: detect works on the first capture, then waits.
  const fs::path dir = path("detect_interrupted");
  fs::copy(render_dir(), dir, fs::copy_options::recursive);
  const std::string truth = read_text(dir / "ground_truth.jsonl");
  fs::remove(dir / "ground_truth.jsonl");
  ASSERT_EQ(::mkfifo((dir / "ground_truth.jsonl").c_str(), 0600), 0);
  fs::create_directories(dir / "out");
  const pid_t pid = start({"detect", dir.string(), "-o", (dir / "out" / "dets.jsonl").string()}, dir / "log");
  ASSERT_GT(pid, 0);
  const int fd = ::open((dir / "ground_truth.jsonl").c_str(), O_WRONLY);
  ASSERT_GE(fd, 0);
  const std::string first = truth.substr(0, truth.find('\n') + 1);
  ASSERT_GT(::write(fd, first.data(), first.size()), 0);
  expect_clean_interrupt(pid, dir / "out", dir / "out" / "dets.jsonl", fd);
}

}  // namespace
}  // namespace mvskel::cli
