// Per-camera capture clocks and the merged capture-time schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/sensor/camera_clock.hpp"

namespace mvskel::sim::sensor {
namespace {

TEST(CameraClock, NominalRateAndOffsetWithoutJitter) {
  CameraClockParams p;
  p.offset_s = 0.004;
  const CameraClock clock(p, 1, 0);
  const auto s = clock.schedule(10.0);
  ASSERT_EQ(s.size(), 300u);  // 0.004 + k / 30 < 10 for k = 0..299
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].frame_index, i);
    EXPECT_DOUBLE_EQ(s[i].stamp_s, static_cast<double>(i) / 30.0 + 0.004);
  }
  const double mean_rate = (s.size() - 1) / (s.back().stamp_s - s.front().stamp_s);
  EXPECT_NEAR(mean_rate, 30.0, 1e-9);
}

TEST(CameraClock, JitterStdIsTruncatedGaussian) {
  CameraClockParams p;
  p.offset_s = 0.01;
  p.jitter_s = 0.002;
  const CameraClock clock(p, 7, 2);
  const auto s = clock.schedule(200.0);
  double sum = 0, sum2 = 0, worst = 0;
  for (const auto& c : s) {
    const double r = c.stamp_s - (static_cast<double>(c.frame_index) / 30.0 + 0.01);
    sum += r;
    sum2 += r * r;
    worst = std::max(worst, std::fabs(r));
  }
  const double n = static_cast<double>(s.size());
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // A normal truncated at +-3 sigma has std 0.9866 sigma.
  EXPECT_NEAR(sd, 0.9866 * 0.002, 0.05 * 0.002);
  EXPECT_NEAR(mean, 0.0, 1e-4);
  EXPECT_LE(worst, 3 * 0.002 + 1e-12);
  // The mean rate stays nominal.
  EXPECT_NEAR((n - 1) / (s.back().stamp_s - s.front().stamp_s), 30.0, 0.01);
}

TEST(CameraClock, DropsConsumeTheirIndexAtTheirRate) {
  CameraClockParams p;
  p.drop_probability = 0.1;
  p.jitter_s = 0.001;
  p.offset_s = 0.01;  // every nominal capture lies inside [0, 100 s)
  const CameraClock dropping(p, 3, 1);
  CameraClockParams no_drop = p;
  no_drop.drop_probability = 0.0;
  const CameraClock full(no_drop, 3, 1);
  const auto s = dropping.schedule(100.0);
  const auto all = full.schedule(100.0);
  ASSERT_EQ(all.size(), 3000u);
  EXPECT_NEAR(1.0 - static_cast<double>(s.size()) / 3000.0, 0.1, 0.015);
  // A kept frame has the index, stamp and jitter it would have had without drops.
  for (const auto& c : s) {
    ASSERT_LT(c.frame_index, all.size());
    ASSERT_EQ(all[c.frame_index].frame_index, c.frame_index);
    EXPECT_EQ(c.stamp_s, all[c.frame_index].stamp_s);
  }
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_GT(s[i].frame_index, s[i - 1].frame_index);
}

TEST(CameraClock, ColourStampIsDepthStampPlusOffsetAndAllInsideDuration) {
  CameraClockParams p;
  p.jitter_s = 0.001;  // frame 0's depth stamp is within 3 ms of 0, its colour stamp before 0
  p.colour_depth_offset_s = -0.006;
  const CameraClock clock(p, 5, 0);
  const double duration = 3.0;
  const auto s = clock.schedule(duration);
  ASSERT_FALSE(s.empty());
  for (const auto& c : s) {
    EXPECT_EQ(c.colour_stamp_s, c.stamp_s + p.colour_depth_offset_s);
    EXPECT_GE(c.stamp_s, 0.0);
    EXPECT_LT(c.stamp_s, duration);
    EXPECT_GE(c.colour_stamp_s, 0.0);
    EXPECT_LT(c.colour_stamp_s, duration);
  }
  // Frame 0 would have its colour capture before the scene starts: skipped, index consumed.
  EXPECT_GT(s.front().frame_index, 0u);
}

TEST(CameraClock, AnyCaptureRegeneratesAloneAndShorterScheduleIsPrefix) {
  CameraClockParams p;
  p.jitter_s = 0.002;
  p.drop_probability = 0.05;
  p.offset_s = 0.02;
  const CameraClock a(p, 9, 3), b(p, 9, 3);
  const auto s = a.schedule(5.0);
  const auto shorter = b.schedule(2.0);
  for (std::size_t i = 0; i < shorter.size(); ++i) {
    EXPECT_EQ(shorter[i].frame_index, s[i].frame_index);
    EXPECT_EQ(shorter[i].stamp_s, s[i].stamp_s);
  }
  for (const auto& c : s) {
    const auto again = b.capture(c.frame_index, 5.0);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->stamp_s, c.stamp_s);
  }
  // Another camera or another seed: other jitter.
  EXPECT_NE(CameraClock(p, 9, 4).capture(5, 5.0).value_or(Capture{}).stamp_s, a.capture(5, 5.0).value_or(Capture{}).stamp_s);
}

TEST(MergeSchedules, CaptureTimeOrderTiesByCameraIndex) {
  std::vector<CameraClock> clocks;
  CameraClockParams synced;  // cameras 0 and 1: identical stamps (ties)
  clocks.emplace_back(synced, 1, 0);
  clocks.emplace_back(synced, 1, 1);
  CameraClockParams free_running;
  free_running.rate_hz = 29.97;
  free_running.offset_s = 0.013;
  free_running.jitter_s = 0.002;
  free_running.drop_probability = 0.02;
  clocks.emplace_back(free_running, 1, 2);
  free_running.offset_s = 0.021;
  clocks.emplace_back(free_running, 1, 3);
  const auto merged = merged_schedule(clocks, 4.0);
  std::size_t total = 0;
  for (const auto& c : clocks) total += c.schedule(4.0).size();
  ASSERT_EQ(merged.size(), total);
  int ties = 0;
  for (std::size_t i = 1; i < merged.size(); ++i) {
    const auto &a = merged[i - 1], &b = merged[i];
    ASSERT_LE(a.stamp_s, b.stamp_s);
    if (a.stamp_s == b.stamp_s) {
      ++ties;
      ASSERT_LT(a.camera_index, b.camera_index);
    }
  }
  EXPECT_EQ(ties, 120);  // every capture of the two synchronised cameras
  // Per camera, the merged order keeps the camera's own order.
  std::vector<long long> last(4, -1);
  for (const auto& c : merged) {
    EXPECT_GT(static_cast<long long>(c.frame_index), last[c.camera_index]);
    last[c.camera_index] = static_cast<long long>(c.frame_index);
  }
}

TEST(CameraClock, RejectsBadParameters) {
  CameraClockParams p;
  p.rate_hz = 0;
  EXPECT_THROW(CameraClock(p, 1, 0), core::InputError);
  p = {};
  p.drop_probability = 1.5;
  EXPECT_THROW(CameraClock(p, 1, 0), core::InputError);
  p = {};
  p.jitter_s = -0.001;
  EXPECT_THROW(CameraClock(p, 1, 0), core::InputError);
  p = {};
  p.jitter_s = 0.006;  // 3 sigma = 18 ms > half a 30 Hz period
  EXPECT_THROW(CameraClock(p, 1, 0), core::InputError);
}

}  // namespace
}  // namespace mvskel::sim::sensor
