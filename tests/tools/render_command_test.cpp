// `mvskel render` end to end (the built binary): the same scene twice gives byte-identical folders,
// and an interrupted run leaves only complete, listed frames and no manifest.
#include <csignal>
#include <fstream>
#include <map>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mvskel/pipeline/child_process.hpp"
#include "mvskel/sim/io/image_io.hpp"
#include "mvskel/sim/io/recorder.hpp"
#include "sim/simulator/sim_test_util.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;

const fs::path kBinary = fs::path(MVSKEL_BINARY_DIR) / "bin" / "mvskel";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("mvskel_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Starts `mvskel render ARGS...` with stdout and stderr into `log`.
pid_t start_render(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv{kBinary.string(), "render"};
  argv.insert(argv.end(), args.begin(), args.end());
  return pipeline::spawn_logged(argv, log);
}

int wait_status(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::map<std::string, std::string> folder_contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

std::size_t line_count(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) ++n;
  return n;
}

const std::string kTinyScene = (sim::simulator::test::scenes_dir() / "ci_tiny.yaml").string();

TEST(RenderCommand, SameSceneTwiceGivesByteIdenticalFiles) {
  ASSERT_TRUE(fs::exists(kBinary)) << kBinary << " (build the mvskel target)";
  const fs::path a = fresh_dir("a"), b = fresh_dir("b");
  for (const fs::path& d : {a, b}) {
    const pid_t pid = start_render({kTinyScene, "-o", d.string(), "--frames", "3"}, d.string() + ".log");
    ASSERT_GT(pid, 0);
    const int status = wait_status(pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(d.string() + ".log");
  }
  const auto fa = folder_contents(a), fb = folder_contents(b);
  ASSERT_TRUE(fa.count("manifest.json"));
  EXPECT_EQ(line_count(a / "frames.jsonl"), 6u);  // 2 cameras x 3 frames
  // Colour, depth EXR + mm PNG, registered, 4 label images per capture, plus calibration.
  EXPECT_GE(fa.size(), 6u * 8u + 3u);
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fa) {
    const auto other = fb.find(name);
    ASSERT_NE(other, fb.end()) << name << " only in the first run";
    EXPECT_TRUE(bytes == other->second) << name << " differs between two runs of the same scene";
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

// An interrupted render (SIGTERM, as `timeout` or a scheduler sends it) keeps its promise: the
// index lists only frames whose files are all there and decode, no temp file is left, and there
// is no manifest, not even a stale one from an earlier complete run into the same folder.
TEST(RenderCommand, InterruptedRunLeavesNoHalfWrittenFrameAndNoManifest) {
  ASSERT_TRUE(fs::exists(kBinary)) << kBinary;
  const fs::path dir = fresh_dir("interrupted");
  const std::string log = dir.string() + ".log";
  {
    const pid_t pid = start_render({kTinyScene, "-o", dir.string(), "--frames", "1"}, log);
    ASSERT_GT(pid, 0);
    const int status = wait_status(pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(log);
    ASSERT_TRUE(fs::exists(dir / "manifest.json"));
    ASSERT_EQ(line_count(dir / "frames.jsonl"), 2u);
  }

  // The whole scene (120 captures) into the same folder, which --overwrite first empties of the
  // run above; interrupted once a few of its own frames are listed.
  const pid_t pid = start_render({kTinyScene, "-o", dir.string(), "--overwrite"}, log);
  ASSERT_GT(pid, 0);
  bool started = false;
  for (int i = 0; i < 2400 && !started; ++i) {  // a bound, not a timing check: up to 2 minutes
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    started = !fs::exists(dir / "manifest.json") && line_count(dir / "frames.jsonl") >= 3;
  }
  ::kill(pid, SIGTERM);
  const int status = wait_status(pid);
  ASSERT_TRUE(started) << "render never listed 3 frames: " << slurp(log);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "an interrupted run must not report success";

  EXPECT_FALSE(fs::exists(dir / "manifest.json")) << "manifest of an interrupted run";
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temp file left: " << e.path();

  // Every listed capture: all its files exist and decode.
  std::ifstream index(dir / "frames.jsonl");
  std::string line;
  std::size_t listed = 0;
  while (std::getline(index, line)) {
    ASSERT_FALSE(line.empty());
    const auto j = nlohmann::json::parse(line, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "cut line in frames.jsonl: " << line;
    ++listed;
    for (const auto& [key, rel] : j.at("files").items()) {
      const fs::path file = dir / rel.get<std::string>();
      ASSERT_TRUE(fs::exists(file)) << key << ": " << file;
      const cv::Mat img =
          file.extension() == ".exr" ? sim::io::read_depth_exr(file) : cv::imread(file.string(), cv::IMREAD_UNCHANGED);
      EXPECT_FALSE(img.empty()) << key << ": " << file << " does not decode";
    }
  }
  EXPECT_GE(listed, 3u);
  EXPECT_EQ(line_count(dir / "ground_truth.jsonl"), listed) << "truth and frame index disagree";
  // The reader used by `mvskel detect` accepts the folder as it is.
  const auto entries = sim::io::read_frame_index(dir);
  ASSERT_EQ(entries.size(), listed);
  const core::RgbdFrame last = sim::io::load_recorded_frame(entries.back());
  EXPECT_FALSE(last.depth_m.empty());
  EXPECT_FALSE(last.colour_bgr.empty());
  fs::remove_all(dir);
  fs::remove(log);
}

}  // namespace
}  // namespace mvskel::cli
