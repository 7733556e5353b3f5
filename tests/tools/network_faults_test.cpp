// The camera network under the faults `mvskel launch --fault` injects, end to end over DDS on
// loopback (docs/network.md, "Faults"): a camera clock ahead, jumping or behind; a camera node or
// the fusion node killed and restarted; lost, delayed and reordered skeleton messages; a slow
// detector. Each test asserts what must survive: the other camera's detections all fused, the
// person tracked on, the fault counted in the report. Clock faults run in lockstep (exact figures);
// the others need wall time and run paced (half or quarter speed) on ci_tiny (two cameras, one
// person).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/dds_domain.hpp"

namespace mvskel::cli {
namespace {

namespace fs = std::filesystem;
using test::run;
using test::shell_arg;

using test::kTinyScene;

// `mvskel launch ci_tiny ARGS -o DIR` in a domain of its own; the report's info.network.
nlohmann::json launch(const std::string& args, test::DomainSlot slot) {
  const fs::path dir = test::fresh_output_dir("network-faults", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const test::CommandResult r = run("launch " + shell_arg(kTinyScene) + " " + args + " --domain " +
                                    std::to_string(test::dds_domain_for(slot)) + " -o " + shell_arg(dir));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (r.exit_code != 0) return nlohmann::json::object();
  nlohmann::json report = test::read_json(dir / "report.json");
  nlohmann::json net = report["info"]["network"];
  net["report"] = report;
  net["output"] = r.output;
  return net;
}

const nlohmann::json& fused(const nlohmann::json& net, const char* camera) { return net["nodes"]["fusion"]["cameras"][camera]; }
std::uint64_t u(const nlohmann::json& j, const char* key) { return j.value(key, std::uint64_t{0}); }

// The camera that keeps a good clock: every detection it sent was fused, none refused as late.
void expect_all_fused(const nlohmann::json& net, const char* camera) {
  const nlohmann::json& c = fused(net, camera);
  EXPECT_GT(u(c, "received"), 0u) << c;
  EXPECT_EQ(u(c, "dropped_late"), 0u) << c;
  EXPECT_EQ(u(c, "applied"), u(c, "received")) << c;
}

TEST(NetworkFaults, ACameraClockFiveSecondsAheadIsReStampedAndPoisonsNoOne) {
  const nlohmann::json net = launch("--lockstep --duration 1 --fault clock:C2=5", test::kSlotFaultClockAhead);
  ASSERT_TRUE(net.contains("nodes"));
  expect_all_fused(net, "C0");
  const nlohmann::json& c2 = fused(net, "C2");
  EXPECT_EQ(u(c2, "clock_corrected"), u(c2, "received")) << c2;  // every one of its stamps re-stamped
  EXPECT_EQ(u(c2, "dropped_late"), 0u) << c2;
  EXPECT_NEAR(c2.value("clock_ahead_s", 0.0), 5.0, 0.1) << c2;
  EXPECT_EQ(net["report"]["info"]["fusion"]["tracks_created"], 1);
  EXPECT_NE(net["output"].get<std::string>().find("re-stamped"), std::string::npos) << net["output"];
}

TEST(NetworkFaults, ACameraClockJumpIsFollowedFromTheJumpOn) {
  const nlohmann::json net = launch("--lockstep --duration 1 --fault clock:C2=5@0.5", test::kSlotFaultClockJump);
  ASSERT_TRUE(net.contains("nodes"));
  expect_all_fused(net, "C0");
  const nlohmann::json& c2 = fused(net, "C2");
  // Half of its captures come after the jump: those, and only those, are re-stamped.
  EXPECT_GT(u(c2, "clock_corrected"), 5u) << c2;
  EXPECT_LT(u(c2, "clock_corrected"), u(c2, "received")) << c2;
  EXPECT_EQ(u(c2, "dropped_late"), 0u) << c2;
  EXPECT_EQ(net["report"]["info"]["fusion"]["tracks_created"], 1);
}

TEST(NetworkFaults, ACameraClockBehindLosesOnlyThatCamerasDetectionsAndCountsThem) {
  // 0.2 s behind is older than the fusion's 0.15 s late window: its detections come too late to be
  // fused in order. They are refused and counted, never re-stamped (a clock behind looks like a
  // slow link), and the other camera loses nothing.
  const nlohmann::json net = launch("--lockstep --duration 1 --fault clock:C2=-0.2", test::kSlotFaultClockBehind);
  ASSERT_TRUE(net.contains("nodes"));
  expect_all_fused(net, "C0");
  const nlohmann::json& c2 = fused(net, "C2");
  EXPECT_GT(u(c2, "dropped_late"), 0u) << c2;
  EXPECT_EQ(u(c2, "clock_corrected"), 0u) << c2;
  EXPECT_EQ(net["report"]["info"]["fusion"]["tracks_created"], 1);
}

TEST(NetworkFaults, AKilledCameraNodeRejoinsAndTheOtherKeepsThePersonTracked) {
  const nlohmann::json net = launch("--speed 0.5 --duration 2 --fault kill:camera-C2@0.6", test::kSlotFaultKillCamera);
  ASSERT_TRUE(net.contains("restarts"));
  ASSERT_EQ(net["restarts"].size(), 1u) << net["restarts"];
  const nlohmann::json& k = net["restarts"][0];
  EXPECT_EQ(k["node"], "camera-C2");
  // It rejoined: its skeletons came again after the restart (how soon is a figure of the machine,
  // in the report and docs/network.md, not asserted here).
  ASSERT_FALSE(k["first_output_after_restart_s"].is_null()) << k;
  EXPECT_GT(k["first_output_after_restart_s"].get<double>(), 0.0) << k;
  // C0 saw the person all along: the track lived through the gap, and the gap is in the report.
  EXPECT_EQ(net["report"]["info"]["fusion"]["tracks_created"], 1);
  EXPECT_GT(net["cameras"]["C2"]["longest_gap_s"].get<double>(), 0.2) << net["cameras"];
  EXPECT_LT(net["cameras"]["C0"]["longest_gap_s"].get<double>(), net["cameras"]["C2"]["longest_gap_s"].get<double>());
  EXPECT_NE(net["output"].get<std::string>().find("restarted"), std::string::npos) << net["output"];
}

TEST(NetworkFaults, AKilledFusionNodeComesBackAndReacquiresEveryoneWithinTwoSeconds) {
  // At a quarter of real time, so that a new fusion node (a program start, the scene and its
  // settings, discovery: seconds of wall time on a loaded machine) is up with scene time to spare.
  const nlohmann::json net = launch("--speed 0.25 --duration 2.5 --fault kill:fusion@0.5", test::kSlotFaultKillFusion);
  ASSERT_TRUE(net.contains("restarts"));
  ASSERT_EQ(net["restarts"].size(), 1u) << net["restarts"];
  const nlohmann::json& k = net["restarts"][0];
  EXPECT_EQ(k["node"], "fusion");
  ASSERT_FALSE(k["everyone_tracked_after_s"].is_null()) << k;
  EXPECT_LE(k["everyone_tracked_after_s"].get<double>(), 2.0) << k;
  EXPECT_GT(net["messages"]["tracks"].get<int>(), 0);
}

TEST(NetworkFaults, LostAndReorderedSkeletonMessagesAreCountedAndTrackingGoesOn) {
  // A jitter of 0.5 s reorders C2's messages even when a loaded machine renders captures slower
  // than the frame period; most of them then come later than the late window, and are counted.
  // At a quarter of real time, so that C0's detections, which the scene clock lets go 0.15 s of
  // scene after their capture, have 0.6 s of wall time to come through a loaded machine.
  const nlohmann::json net =
      launch("--speed 0.25 --duration 2 --fault loss:C2=0.3 --fault delay:C2=0.02 --fault jitter:C2=0.5", test::kSlotFaultLink);
  ASSERT_TRUE(net.contains("nodes"));
  const nlohmann::json& link = net["nodes"]["camera-C2"]["faults"];
  EXPECT_GT(u(link, "link_lost"), 0u) << link;
  EXPECT_GT(u(fused(net, "C2"), "reordered"), 0u) << fused(net, "C2");
  EXPECT_FALSE(net["nodes"]["camera-C0"].contains("faults"));  // nothing injected there
  EXPECT_EQ(u(fused(net, "C0"), "dropped_late"), 0u) << fused(net, "C0");
  EXPECT_EQ(net["report"]["info"]["fusion"]["tracks_created"], 1);
  EXPECT_GT(net["report"]["pose"]["UKF"]["steps"].get<int>(), 0);
}

TEST(NetworkFaults, ASlowCameraNodesLateDetectionsAreCountedAndTheOtherIsUnaffected) {
  // Its detector takes 0.2 s per capture (six frame periods; the others' simulated detector next
  // to nothing): it detects one capture in six or so. Each arrives 0.2 s after its capture: older
  // than the fusion's 0.15 s late window, which the scene clock lets pass, so it is refused and
  // counted; on a machine too loaded for the simulator to keep pace scene time waits for the
  // renderer, and some are fused. Either way each one is accounted for and the other camera loses
  // nothing (at a quarter of real time, so that C0's have 0.6 s of wall time within the window).
  const nlohmann::json net = launch("--speed 0.25 --duration 2 --fault slow:C2=0.2", test::kSlotFaultSlow);
  ASSERT_TRUE(net.contains("nodes"));
  EXPECT_LT(u(net["nodes"]["camera-C2"], "processed"), u(net["nodes"]["camera-C0"], "processed"));
  const nlohmann::json& c2 = fused(net, "C2");
  EXPECT_GT(u(c2, "received"), 0u) << c2;
  EXPECT_EQ(u(c2, "applied") + u(c2, "dropped_late"), u(c2, "received")) << c2;
  expect_all_fused(net, "C0");
  EXPECT_EQ(net["report"]["info"]["fusion"]["tracks_created"], 1);
}

TEST(NetworkFaults, ABadFaultSpecIsRefusedNamingIt) {
  const std::pair<const char*, const char*> refused[] = {
      {"clock:C9=1", "C9"}, {"loss:C2=1.5", "loss:C2=1.5"}, {"kill:camera-C2", "kill:camera-C2"},
      {"warp:C2=1", "warp:C2=1"}, {"delay:C2=-1", "delay:C2=-1"}, {"kill:camera-C7@1", "camera-C7"}};
  for (const auto& [spec, named] : refused) {
    const test::CommandResult r = run("launch " + shell_arg(kTinyScene) + " --speed 0.5 --fault " + spec + " -o /nonexistent/x");
    EXPECT_EQ(r.exit_code, 2) << spec << ": " << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << spec << ": " << r.output;
  }
  const test::CommandResult r = run("launch " + shell_arg(kTinyScene) + " --lockstep --fault kill:fusion@0.5 -o /nonexistent/x");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace mvskel::cli
