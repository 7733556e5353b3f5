// The fusion node's clock guard: cameras whose clocks agree keep their stamps exactly; a camera
// ahead (constantly, after a jump, or for one message) is put back onto the fusion node's clock
// and can never fuse a stamp after its arrival plus the tolerance; a camera behind keeps its
// stamps and shows its offset; the guard says whether the reference clock and the stamps share a
// time base.
#include <gtest/gtest.h>

#include "mvskel/core/random.hpp"
#include "mvskel/pipeline/nodes/clock_guard.hpp"

namespace mvskel::pipeline::nodes {
namespace {

constexpr double kPeriod = 1.0 / 30.0;

// Camera c's capture k: true stamp, arrival after a latency in [2, 12) ms on the fusion clock.
struct Arrival {
  double true_stamp_s, arrival_s;
};
Arrival arrival(core::Rng& rng, int camera, int k) {
  const double t = k * kPeriod + 0.009 * camera;
  return {t, t + rng.uniform(0.002, 0.012)};
}

TEST(ClockGuard, CamerasWhoseClocksAgreeKeepTheirStampsExactly) {
  ClockGuard guard(3, {});
  core::Rng rng(1);
  for (int k = 0; k < 300; ++k)
    for (int c = 0; c < 3; ++c) {
      const Arrival a = arrival(rng, c, k);
      EXPECT_EQ(guard.stamp_to_fuse(c, a.true_stamp_s, a.arrival_s), a.true_stamp_s);
    }
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(guard.camera(c).corrected, 0u);
    EXPECT_GE(guard.camera(c).offset_s, 0.002);
    EXPECT_LT(guard.camera(c).offset_s, 0.012);
  }
}

TEST(ClockGuard, ACameraAheadIsPutBackOntoTheFusionClockWithinTheLatencySpread) {
  for (double ahead_s : {0.2, 5.0}) {
    ClockGuard guard(3, {});
    core::Rng rng(2);
    for (int k = 0; k < 300; ++k)
      for (int c = 0; c < 3; ++c) {
        const Arrival a = arrival(rng, c, k);
        const double stamp = a.true_stamp_s + (c == 1 ? ahead_s : 0.0);
        const double fused = guard.stamp_to_fuse(c, stamp, a.arrival_s);
        if (c != 1) {
          EXPECT_EQ(fused, stamp);
          continue;
        }
        EXPECT_LE(fused, a.arrival_s) << "never from the future";
        // From the third capture on, both estimates rest on the least delayed arrivals.
        if (k > 2) {
          EXPECT_NEAR(fused, a.true_stamp_s, 0.011) << ahead_s << " s ahead, capture " << k;
        }
      }
    EXPECT_EQ(guard.camera(1).corrected, 300u);
    EXPECT_NEAR(guard.camera(1).max_correction_s, -ahead_s, 0.011);
    EXPECT_EQ(guard.camera(0).corrected + guard.camera(2).corrected, 0u);
  }
}

TEST(ClockGuard, AJumpForwardIsCorrectedFromItsFirstMessage) {
  ClockGuard guard(2, {});
  core::Rng rng(3);
  for (int k = 0; k < 200; ++k)
    for (int c = 0; c < 2; ++c) {
      const Arrival a = arrival(rng, c, k);
      const double stamp = a.true_stamp_s + (c == 1 && k >= 100 ? 5.0 : 0.0);
      const double fused = guard.stamp_to_fuse(c, stamp, a.arrival_s);
      if (c == 1 && k >= 100) {
        EXPECT_NEAR(fused, a.true_stamp_s, 0.011) << k;
      } else {
        EXPECT_EQ(fused, stamp);
      }
    }
  EXPECT_EQ(guard.camera(1).corrected, 100u);
}

TEST(ClockGuard, OneMessageStampedAheadLeavesTheCamerasNextMessagesAlone) {
  ClockGuard guard(2, {});
  core::Rng rng(4);
  for (int k = 0; k < 100; ++k)
    for (int c = 0; c < 2; ++c) {
      const Arrival a = arrival(rng, c, k);
      const double stamp = a.true_stamp_s + (c == 1 && k == 50 ? 5.0 : 0.0);
      const double fused = guard.stamp_to_fuse(c, stamp, a.arrival_s);
      if (c == 1 && k == 50) {
        EXPECT_LE(fused, a.arrival_s);
        EXPECT_GT(fused, a.arrival_s - 0.05);
      } else {
        EXPECT_EQ(fused, stamp) << "camera " << c << " capture " << k;
      }
    }
  EXPECT_EQ(guard.camera(1).corrected, 1u);
}

TEST(ClockGuard, ACameraBehindKeepsItsStampsAndShowsItsOffset) {
  ClockGuard guard(2, {});
  core::Rng rng(5);
  for (int k = 0; k < 100; ++k)
    for (int c = 0; c < 2; ++c) {
      const Arrival a = arrival(rng, c, k);
      const double stamp = a.true_stamp_s - (c == 1 ? 0.2 : 0.0);
      EXPECT_EQ(guard.stamp_to_fuse(c, stamp, a.arrival_s), stamp);
    }
  EXPECT_EQ(guard.camera(1).corrected, 0u);
  EXPECT_NEAR(guard.camera(1).offset_s - guard.typical_latency_s(), 0.2, 0.011);
}

TEST(ClockGuard, NoStampIsEverFusedAfterItsArrivalPlusTheTolerance) {
  // Property: whatever the stamps (ahead, behind, jumping, glitching), what is fused is never
  // later than the arrival plus the tolerance, and a stamp within that bound is kept as it is.
  const ClockGuardSettings settings{0.05, 1.0};
  core::Rng rng(6);
  for (int run = 0; run < 20; ++run) {
    ClockGuard guard(4, settings);
    double now = 0.0;
    for (int i = 0; i < 2000; ++i) {
      now += rng.uniform(0.0, 0.01);
      const int c = static_cast<int>(rng.below(4));
      const double error = rng.bernoulli(0.1) ? rng.uniform(-10.0, 10.0) : rng.uniform(-0.1, 0.1);
      const double stamp = now - rng.uniform(0.0, 0.2) + error;
      const double fused = guard.stamp_to_fuse(c, stamp, now);
      EXPECT_LE(fused, now + settings.tolerance_s);
      if (stamp <= now + settings.tolerance_s) {
        EXPECT_EQ(fused, stamp);
      }
    }
  }
}

TEST(ClockGuard, AgreesOnlyWhenTheReferenceAndTheStampsShareATimeBase) {
  ClockGuard guard(2, {});
  EXPECT_FALSE(guard.agrees_within(0.15)) << "nothing seen: nothing to agree with";
  core::Rng rng(7);
  // Scene-time stamps against a wall clock (a replay with no rt/clock): every camera looks ~1.7e9 s behind.
  const double wall_s = 1.7e9;
  for (int k = 0; k < 10; ++k)
    for (int c = 0; c < 2; ++c) {
      const Arrival a = arrival(rng, c, k);
      guard.stamp_to_fuse(c, a.true_stamp_s, a.arrival_s + wall_s);
    }
  EXPECT_FALSE(guard.agrees_within(0.15));
  // Then the simulated clock comes: the arrivals' base is the stamps' and the guard agrees at once.
  for (int k = 10; k < 20; ++k)
    for (int c = 0; c < 2; ++c) {
      const Arrival a = arrival(rng, c, k);
      guard.stamp_to_fuse(c, a.true_stamp_s, a.arrival_s);
    }
  EXPECT_TRUE(guard.agrees_within(0.15));
  EXPECT_FALSE(guard.agrees_within(0.001)) << "the latency is 2-12 ms";
  // Cameras all ahead are corrected, not agreed with.
  ClockGuard ahead(1, {});
  ahead.stamp_to_fuse(0, 10.0, 1.0);
  EXPECT_FALSE(ahead.agrees_within(0.15));
}

TEST(ClockGuard, RefusesSettingsThatCannotWork) {
  EXPECT_THROW(ClockGuard(2, {-0.1, 1.0}), std::invalid_argument);
  EXPECT_THROW(ClockGuard(2, {0.1, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mvskel::pipeline::nodes
