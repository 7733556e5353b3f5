// The faults a launch injects: the --fault mini-language, the camera-node options it becomes, and
// the camera's faulty link (losses and delays drawn from the seed, released in due order).
#include <gtest/gtest.h>

#include <algorithm>

#include "nodes/link_faults.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/pipeline/nodes/faults.hpp"

namespace mvskel::pipeline::nodes {
namespace {

using Clock = LinkFaults::Clock;

TEST(FaultSpec, ParsesEveryKind) {
  FaultPlan plan;
  for (const char* spec : {"clock:C1=0.2", "clock:C2=5@1.5", "loss:C1=0.25", "delay:C1=0.03", "jitter:C1=0.1",
                           "slow:C3=0.2", "kill:camera-C1@2", "kill:fusion@3+1.5"})
    add_fault(plan, spec);
  const CameraFaults& c1 = plan.cameras.at("C1");
  EXPECT_EQ(c1.clock_offset_s, 0.2);
  EXPECT_EQ(c1.drop_probability, 0.25);
  EXPECT_EQ(c1.extra_latency_s, 0.03);
  EXPECT_EQ(c1.latency_jitter_s, 0.1);
  EXPECT_EQ(plan.cameras.at("C2").clock_jump_s, 5.0);
  EXPECT_EQ(plan.cameras.at("C2").clock_jump_at_s, 1.5);
  EXPECT_EQ(plan.cameras.at("C3").processing_s, 0.2);
  ASSERT_EQ(plan.kills.size(), 2u);
  EXPECT_EQ(plan.kills[0].node, "camera-C1");
  EXPECT_EQ(plan.kills[0].at_s, 2.0);
  EXPECT_EQ(plan.kills[0].restart_after_s, 0.5);
  EXPECT_EQ(plan.kills[1].node, "fusion");
  EXPECT_EQ(plan.kills[1].restart_after_s, 1.5);
  EXPECT_TRUE(plan.needs_pacing());
}

TEST(FaultSpec, ClockFaultsAloneWorkInLockstep) {
  FaultPlan plan;
  add_fault(plan, "clock:C1=5");
  add_fault(plan, "clock:C2=-0.2@1");
  EXPECT_FALSE(plan.needs_pacing());
}

TEST(FaultSpec, BadSpecsAreRefusedNamingTheSpec) {
  for (const char* spec : {"clock", "clock:C1", "clock:C1=x", "loss:C1=1.5", "delay:C1=-1", "warp:C1=1",
                           "kill:C1", "kill:monitor@1", "kill:fusion@-1", "kill:fusion@1+x", "clock:=1"}) {
    FaultPlan plan;
    try {
      add_fault(plan, spec);
      ADD_FAILURE() << spec << " was accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
    }
    EXPECT_TRUE(plan.empty()) << spec;
  }
}

TEST(FaultSpec, CameraFaultsBecomeCameraNodeOptionsExactly) {
  FaultPlan plan;
  add_fault(plan, "clock:C1=0.1@0.7");
  add_fault(plan, "loss:C1=0.3");
  const std::vector<std::string> args = camera_node_args(plan.cameras.at("C1"));
  const std::vector<std::string> want = {"--clock-jump-s", "0.10000000000000001", "--clock-jump-at-s",
                                         "0.69999999999999996", "--drop-probability", "0.29999999999999999"};
  EXPECT_EQ(args, want);
  EXPECT_TRUE(camera_node_args(CameraFaults{}).empty());
}

TEST(CameraFaults, TheClockStampsCapturesWithItsOffsetAndJump) {
  CameraFaults f;
  f.clock_offset_s = 0.2;
  f.clock_jump_s = 5.0;
  f.clock_jump_at_s = 1.0;
  EXPECT_EQ(f.clock_stamp_s(0.5), 0.7);
  EXPECT_EQ(f.clock_stamp_s(1.0), 6.2);
}

core::Detection detection(std::uint64_t frame) {
  core::Detection d;
  d.camera_index = 1;
  d.frame_index = frame;
  d.stamp_s = static_cast<double>(frame) / 30.0;
  return d;
}

TEST(LinkFaults, LosesAboutTheProbabilityAndTheSameMessagesForTheSameSeed) {
  CameraFaults f;
  f.drop_probability = 0.3;
  const auto lost = [&](std::uint64_t seed) {
    LinkFaults link(f, 1.0, seed, 1);
    std::vector<std::uint64_t> out;
    for (std::uint64_t k = 0; k < 2000; ++k)
      if (!link.send(detection(k), 0.0, Clock::now())) out.push_back(k);
    EXPECT_EQ(link.lost(), out.size());
    return out;
  };
  const std::vector<std::uint64_t> a = lost(7), b = lost(7), c = lost(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NEAR(static_cast<double>(a.size()) / 2000.0, 0.3, 0.03);
}

TEST(LinkFaults, HoldsEachMessageForItsDelayAndReleasesInDueOrder) {
  CameraFaults f;
  f.extra_latency_s = 0.05;
  f.latency_jitter_s = 0.2;  // six frame periods: reorders
  LinkFaults link(f, 0.5, 1, 1);  // at half speed, delays take twice as long on the wall clock
  const Clock::time_point t0{};
  for (std::uint64_t k = 0; k < 100; ++k) link.send(detection(k), 0.0, t0 + std::chrono::milliseconds(67 * k));
  EXPECT_EQ(link.held(), 100u);
  std::vector<std::uint64_t> order;
  link.release(t0 + std::chrono::milliseconds(67 * 99 + 99), [&](const core::Detection& d, double) {
    order.push_back(d.frame_index);
  });
  EXPECT_EQ(link.held(), 100u - order.size());
  // Nothing comes out before its extra latency (0.1 s of wall clock at half speed).
  link.release(Clock::time_point::max(), [&](const core::Detection& d, double) { order.push_back(d.frame_index); });
  ASSERT_EQ(order.size(), 100u);
  EXPECT_FALSE(std::is_sorted(order.begin(), order.end()));
  EXPECT_EQ(link.held(), 0u);
  EXPECT_FALSE(link.next_due().has_value());
}

TEST(LinkFaults, NoMessageLeavesBeforeItsExtraLatency) {
  CameraFaults f;
  f.extra_latency_s = 0.1;
  LinkFaults link(f, 1.0, 1, 1);
  const Clock::time_point t0{};
  link.send(detection(0), 0.0, t0);
  int released = 0;
  link.release(t0 + std::chrono::milliseconds(99), [&](const core::Detection&, double) { ++released; });
  EXPECT_EQ(released, 0);
  EXPECT_EQ(*link.next_due(), t0 + std::chrono::milliseconds(100));
  link.release(t0 + std::chrono::milliseconds(100), [&](const core::Detection&, double) { ++released; });
  EXPECT_EQ(released, 1);
}

TEST(LinkFaults, RefusesImpossibleSettings) {
  CameraFaults f;
  f.drop_probability = 2.0;
  EXPECT_THROW(LinkFaults(f, 1.0, 1, 1), core::InputError);
  f.drop_probability = 0.0;
  f.extra_latency_s = -1.0;
  EXPECT_THROW(LinkFaults(f, 1.0, 1, 1), core::InputError);
  f.extra_latency_s = 0.0;
  EXPECT_THROW(LinkFaults(f, 0.0, 1, 1), core::InputError);
}

}  // namespace
}  // namespace mvskel::pipeline::nodes
