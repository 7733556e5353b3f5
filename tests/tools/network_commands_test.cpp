// The camera network's commands end to end, as separate processes over DDS on loopback: `mvskel
// launch --lockstep` gives exactly `mvskel bench`'s figures; a paced run completes and counts
// what pacing drops; the fusion node drops bad messages with one log line per camera and says
// when a node was started with another rig. Every test joins a domain of its own and stops every
// process it started.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "mvskel/network/convert.hpp"
#include "mvskel/network/topics.hpp"
#include "mvskel/pipeline/child_process.hpp"
#include "mvskel/pipeline/nodes/status_board.hpp"
#include "support/cli_run.hpp"
#include "support/dds_domain.hpp"
#include "support/owned_process.hpp"

namespace mvskel::cli {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::run;
using test::shell_arg;

using test::kTinyScene;

using test::read_json;

fs::path fresh_dir(const std::string& name) { return test::fresh_output_dir("network", name); }

using test::OwnedProcess;

// bench and a lockstep launch of the same scene give the same pose and tracking figures, the same
// fusion counters and the same samples, byte for byte.
void expect_launch_equals_bench(const std::string& extra, test::DomainSlot slot, const std::string& name) {
  const fs::path dir = fresh_dir(name);
  const test::CommandResult bench = run("bench " + shell_arg(kTinyScene) + extra + " -o " + shell_arg(dir / "bench"));
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  const test::CommandResult launch =
      run("launch " + shell_arg(kTinyScene) + extra + " --lockstep --domain " +
          std::to_string(test::dds_domain_for(slot)) + " -o " + shell_arg(dir / "launch"));
  ASSERT_EQ(launch.exit_code, 0) << launch.output;
  const nlohmann::json a = read_json(dir / "bench" / "report.json"), b = read_json(dir / "launch" / "report.json");
  EXPECT_EQ(a["pose"], b["pose"]);
  EXPECT_EQ(a["tracking"], b["tracking"]);
  EXPECT_EQ(a["info"]["fusion"], b["info"]["fusion"]);
  EXPECT_EQ(a["info"]["captures"], b["info"]["captures"]);
  for (const char* f : {"pose_joints.csv", "tracking.csv", "samples.csv"})
    EXPECT_EQ(test::read_text(dir / "bench" / f), test::read_text(dir / "launch" / f)) << f;
  EXPECT_EQ(b["info"]["network"]["mode"], "lockstep");
  EXPECT_EQ(b["info"]["network"]["nodes"]["fusion"]["release"], "data");  // bench's rule, by the data alone
  EXPECT_EQ(b["info"]["network"]["raw_detections_missing"], 0);
  for (const auto& [node, exit] : b["info"]["network"]["exits"].items()) EXPECT_EQ(exit, "exited with status 0") << node;
}

TEST(NetworkCommands, LockstepLaunchGivesBenchsFiguresWithTheSimulatedDetector) {
  expect_launch_equals_bench("", test::kSlotNodesLockstep, "lockstep_simulated");
}

TEST(NetworkCommands, LockstepLaunchGivesBenchsFiguresWithTheCnn) {
  const char* home = std::getenv("HOME");
  const fs::path model = std::getenv("MVSKEL_MODELS_DIR") ? fs::path(std::getenv("MVSKEL_MODELS_DIR")) / "movenet-multipose.onnx"
                                                          : fs::path(home ? home : ".") / ".cache/mvskel/models/movenet-multipose.onnx";
  if (!fs::exists(model)) GTEST_SKIP() << "no " << model << ": run `make models`";
  expect_launch_equals_bench(" --backend movenet --duration 0.4", test::kSlotNodesCnn, "lockstep_cnn");
}

TEST(NetworkCommands, APacedLaunchCompletesAndCountsWhatPacingDrops) {
  const fs::path dir = fresh_dir("paced");
  const test::CommandResult launch =
      run("launch " + shell_arg(kTinyScene) + " --speed 0.5 --duration 1 --rate-hz 20 --domain " +
          std::to_string(test::dds_domain_for(test::kSlotNodesPaced)) + " -o " + shell_arg(dir));
  ASSERT_EQ(launch.exit_code, 0) << launch.output;
  const nlohmann::json r = read_json(dir / "report.json");
  const nlohmann::json& net = r["info"]["network"];
  EXPECT_EQ(net["mode"], "paced");
  EXPECT_EQ(r["info"]["captures"], 60);  // 2 cameras x 30 Hz x 1 s
  std::uint64_t dropped = 0;
  for (const char* cam : {"camera-C0", "camera-C2"}) dropped += net["nodes"][cam]["dropped"].get<std::uint64_t>();
  // Every capture is either detected and scored raw, or counted as dropped on the way.
  EXPECT_EQ(r["pose"]["raw"]["steps"].get<std::uint64_t>() + net["raw_detections_missing"].get<std::uint64_t>(), 60u);
  EXPECT_LE(net["raw_detections_missing"].get<std::uint64_t>(), dropped);
  EXPECT_TRUE(net["nodes"]["sim"].contains("max_lag_s"));
  // Paced, the late window is let go by the simulated clock, and the figures of each detection's way say so.
  EXPECT_EQ(net["nodes"]["fusion"]["release"], "clock");
  EXPECT_EQ(net["nodes"]["fusion"]["clock"], "simulated");
  for (const char* part : {"input_ms", "hold_ms", "release_ms", "handling_ms"})
    EXPECT_GT(net["nodes"]["fusion"][part]["count"].get<int>(), 0) << part;
  EXPECT_GT(net["latency_capture_to_track_ms"]["count"].get<int>(), 0);
  EXPECT_GT(net["messages"]["timed_tracks"].get<int>(), 0);  // --rate-hz outputs came too
  EXPECT_NE(launch.output.find("capture->track latency p50"), std::string::npos);
}

TEST(NetworkCommands, ADetectionsOnlyLaunchRunsWithoutRendererOrCameraNodesAndTracks) {
  const fs::path dir = fresh_dir("detections_only");
  const test::CommandResult launch =
      run("launch " + shell_arg(kTinyScene) + " --detections-only --lockstep --domain " +
          std::to_string(test::dds_domain_for(test::kSlotNodesDetectionsOnly)) + " -o " + shell_arg(dir));
  ASSERT_EQ(launch.exit_code, 0) << launch.output;
  const nlohmann::json r = read_json(dir / "report.json");
  const nlohmann::json& net = r["info"]["network"];
  EXPECT_FALSE(net["nodes"].contains("camera-C0"));
  EXPECT_EQ(r["pose"]["raw"]["steps"], 120);  // 2 cameras x 30 Hz x 2 s, every one detected
  EXPECT_EQ(net["raw_detections_missing"], 0);
  EXPECT_EQ(r["info"]["fusion"]["tracks_created"], 1);
  // No occlusion, no surface offset: the tracks are close to the truth.
  EXPECT_LT(r["pose"]["UKF"]["mpjpe_mm"]["mean"].get<double>(), 60.0) << r["pose"]["UKF"]["mpjpe_mm"];
  EXPECT_GT(net["nodes"]["fusion"]["handling_ms"]["count"].get<int>(), 0);
}

// A fusion node on its own, fed by this test over DDS.
class FusionNodeAlone : public ::testing::Test {
 protected:
  void start(test::DomainSlot slot) {
    domain_ = {test::dds_domain_for(slot), true};
    log_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name()) / "fusion.log";
    node_.pid = pipeline::spawn_logged({test::kMvskelBinary, "fusion-node", kTinyScene, "--domain",
                                        std::to_string(domain_.domain_id), "--loopback"},
                                       log_);
  }
  network::DomainSettings domain_;
  fs::path log_;
  OwnedProcess node_;
};

core::Detection detection(const std::string& camera, int index, double stamp_s) {
  core::Detection d;
  d.camera_name = camera;
  d.camera_index = index;
  d.stamp_s = stamp_s;
  d.skeletons.resize(1);
  for (auto& j : d.skeletons[0].joints) {
    j.valid = true;
    j.p_camera_m = {0.1, 0.2, 3.0};
    j.confidence = 0.9f;
  }
  return d;
}

TEST_F(FusionNodeAlone, DropsMessagesOfUnknownCamerasAndNonFiniteOnesWithOneLogLineEachCamera) {
  start(test::kSlotNodesBadInput);
  network::Participant p(domain_);
  network::Writer<network::msg::SkeletonArray> c0(p, network::topics::skeletons("C0"), network::topics::stream_qos());
  network::Writer<network::msg::SkeletonArray> c2(p, network::topics::skeletons("C2"), network::topics::stream_qos());
  pipeline::nodes::StatusBoard board(p);
  const auto end = std::chrono::steady_clock::now() + 20s;
  while ((c0.matched_readers() == 0 || c2.matched_readers() == 0) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(20ms);
  ASSERT_GT(c0.matched_readers(), 0);
  network::SkeletonArrayOut out;
  for (int k = 0; k < 5; ++k) {
    c0.write(out.build(detection("C9", 0, k * 0.1), 0.0));  // a camera the rig does not have
    core::Detection nan = detection("C2", 1, k * 0.1);
    nan.skeletons[0].joints[3].p_camera_m.x() = std::nan("");
    c2.write(out.build(nan, 0.0));
    c2.write(out.build(detection("C2", 1, k * 0.1), 0.0));  // a good one
  }
  bool counted = false;
  while (!counted && std::chrono::steady_clock::now() < end) {
    board.poll(100ms);
    for (const auto& [name, s] : board.latest())
      if (s.role == "fusion" && s.counters.rejected == 10 && s.counters.processed == 5) counted = true;
  }
  EXPECT_TRUE(counted) << test::read_text(log_);
  node_.stop();
  const std::string log = test::read_text(log_);
  std::size_t lines = 0;
  for (std::size_t at = log.find("dropped"); at != std::string::npos; at = log.find("dropped", at + 1)) ++lines;
  EXPECT_EQ(lines, 2u) << log;  // one for C0's topic, one for C2's
  EXPECT_NE(log.find("names camera 'C9'"), std::string::npos) << log;
  EXPECT_NE(log.find("not finite"), std::string::npos) << log;
}

// With no simulator the fusion node's clock is the wall clock: detections stamped on it are
// applied once the late window has passed them though no newer one comes (the data alone would
// hold the last window's worth until the end of the run), and one arriving for a slot the clock
// has released is refused as late, although it is within the window of the newest stamp.
TEST_F(FusionNodeAlone, OnTheWallClockDetectionsAreReleasedOnceTheWindowHasPassed) {
  start(test::kSlotNodesWallClockRelease);
  network::Participant p(domain_);
  network::Writer<network::msg::SkeletonArray> c0(p, network::topics::skeletons("C0"), network::topics::stream_qos());
  pipeline::nodes::StatusBoard board(p);
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (c0.matched_readers() == 0 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(20ms);
  ASSERT_GT(c0.matched_readers(), 0);
  network::SkeletonArrayOut out;
  double last_stamp_s = 0.0;
  for (int k = 0; k < 5; ++k) {
    core::Detection d = detection("C0", 0, network::wall_clock_s());
    d.frame_index = static_cast<std::uint64_t>(k);
    last_stamp_s = d.stamp_s;
    c0.write(out.build(d, 0.0));
    std::this_thread::sleep_for(10ms);
  }
  // The fusion's counters as the node's latest status says them.
  const auto fusion_detail = [&] {
    board.poll(100ms);
    for (const auto& [name, s] : board.latest())
      if (s.role == "fusion" && !s.detail.empty()) return nlohmann::json::parse(s.detail, nullptr, false);
    return nlohmann::json();
  };
  nlohmann::json detail;
  while (std::chrono::steady_clock::now() < end) {
    detail = fusion_detail();
    if (detail.is_object() && detail["fusion"]["detections_applied"] == 5) break;
  }
  ASSERT_TRUE(detail.is_object()) << test::read_text(log_);
  EXPECT_EQ(detail["fusion"]["detections_applied"], 5) << detail.dump();
  EXPECT_EQ(detail["release"], "clock");
  EXPECT_EQ(detail["clock"], "wall");
  // The window has passed the last stamp on the node's clock; a detection 50 ms before it comes now.
  core::Detection late = detection("C0", 0, last_stamp_s - 0.05);
  late.frame_index = 10;
  c0.write(out.build(late, 0.0));
  while (std::chrono::steady_clock::now() < end) {
    detail = fusion_detail();
    if (detail.is_object() && detail["fusion"]["detections_received"] == 6) break;
  }
  EXPECT_EQ(detail["fusion"]["detections_dropped_late"], 1) << detail.dump();
  EXPECT_EQ(detail["cameras"]["C0"]["dropped_late"], 1) << detail.dump();
  EXPECT_EQ(detail["fusion"]["detections_applied"], 5);
  node_.stop();
}

TEST_F(FusionNodeAlone, SaysWhenANodeWasStartedWithAnotherRig) {
  start(test::kSlotNodesRigMismatch);
  network::Participant p(domain_);
  pipeline::nodes::StatusPublisher other(p, "camera-X", "camera", "X", "X,Y,Z");
  const auto end = std::chrono::steady_clock::now() + 20s;
  std::string log;
  while (std::chrono::steady_clock::now() < end) {
    other.publish(pipeline::nodes::NodeState::Ready, {});
    std::this_thread::sleep_for(200ms);
    log = test::read_text(log_);
    if (log.find("started with cameras X,Y,Z") != std::string::npos) break;
  }
  EXPECT_NE(log.find("node camera-X was started with cameras X,Y,Z, this node with C0,C2"), std::string::npos) << log;
}

TEST(NetworkCommands, EveryNodeExplainsItself) {
  for (const char* command : {"sim-node", "camera-node", "fusion-node", "launch"}) {
    const test::CommandResult r = run(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.output.find("--domain"), std::string::npos) << command << r.output;
  }
  EXPECT_EQ(run("camera-node " + shell_arg(kTinyScene)).exit_code, 2);  // --camera is required
}

}  // namespace
}  // namespace mvskel::cli
