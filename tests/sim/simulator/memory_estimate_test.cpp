// The memory estimate of a render (sim/memory_estimate.hpp): renderer buffers per distinct camera
// intrinsics and per worker, captures in flight per thread. `mvskel check`'s warning is tested
// with the program (tests/tools/check_command_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "mvskel/sim/memory_estimate.hpp"
#include "sim/scene/scene_test_util.hpp"

namespace mvskel::sim {
namespace {

namespace test = scene::test;
using scene::Scene;

// n cameras with explicit square colour images of size_px (no lens distortion), each camera's
// intrinsics distinct when `distinct` (a renderer keeps buffers per distinct intrinsics).
std::string cameras_scene(int n, int size_px, bool distinct) {
  std::string text = "duration_s: 1\ncameras:\n";
  for (int i = 0; i < n; ++i) {
    const double fx = 500.0 + (distinct ? i : 0);
    text += "  - name: C" + std::to_string(i) + "\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n" +
            "    model:\n      colour: {width_px: " + std::to_string(size_px) + ", height_px: " + std::to_string(size_px) +
            ", fx_px: " + std::to_string(fx) + ", fy_px: " + std::to_string(fx) + ", cx_px: " +
            std::to_string(size_px / 2) + ", cy_px: " + std::to_string(size_px / 2) + "}\n" +
            "      depth: {width_px: 512, height_px: 424, fx_px: 365.456, fy_px: 365.456, cx_px: 254.878, "
            "cy_px: 205.395}\n";
  }
  return text;
}

TEST(MemoryEstimate, RendererBuffersPerDistinctIntrinsicsCapturesPerThread) {
  const Scene one = test::parse(cameras_scene(1, 1000, false));
  const Scene same = test::parse(cameras_scene(3, 1000, false));
  const Scene distinct = test::parse(cameras_scene(3, 1000, true));
  const MemoryEstimate a = estimate_memory(one, 1, 1);
  EXPECT_EQ(a.workers, 1);
  EXPECT_EQ(a.captures_in_flight, 2);  // the one built and the caller's
  // 10^6 colour pixels: 84 bytes each in a renderer (52 ideal + 32 real, no distortion), 10 in a
  // capture; the 512x424 depth camera adds its own.
  EXPECT_EQ(a.renderer_bytes, static_cast<std::uint64_t>(84e6 + (52 + 27) * 512.0 * 424));
  EXPECT_EQ(a.capture_bytes, static_cast<std::uint64_t>(10e6 + 7 * 512.0 * 424));
  EXPECT_EQ(estimate_memory(same, 1, 1).renderer_bytes, a.renderer_bytes);
  EXPECT_EQ(estimate_memory(distinct, 1, 1).renderer_bytes, a.renderer_bytes + 2 * static_cast<std::uint64_t>(84e6));

  const MemoryEstimate threaded = estimate_memory(one, 2, 2);
  EXPECT_EQ(threaded.workers, 2);
  EXPECT_EQ(threaded.captures_in_flight, 2 * 3 + 1 + 2 * 3);  // 2 workers (1 + 2 ahead), caller, 2 writers (1 + 2 queued)
  EXPECT_GT(threaded.total_bytes(), a.total_bytes() + a.renderer_bytes);
  EXPECT_EQ(estimate_memory(one, 2, -1).captures_in_flight, 2 * 3 + 1);  // no files written
  EXPECT_THROW(estimate_memory(one, -1, 0), std::invalid_argument);
}

TEST(MemoryEstimate, DistortedLensesDrawALargerIdealImage) {
  const Scene plain = test::parse(cameras_scene(1, 512, false));
  const Scene kinect = test::parse("duration_s: 1\n" + std::string(test::kCamera));  // kinect_v2 preset: distorted depth lens
  const MemoryEstimate e = estimate_memory(kinect, 1, 1);
  // QHD colour (no distortion in the preset) and the 512x424 depth lens, whose ideal image is larger.
  const double colour = 84.0 * 960 * 540;
  EXPECT_GT(static_cast<double>(e.renderer_bytes), colour + 79.0 * 512 * 424);
  EXPECT_LT(static_cast<double>(e.renderer_bytes), colour + (52.0 * 4 + 27) * 512 * 424);
  EXPECT_GT(estimate_memory(plain, 1, 1).total_bytes(), 0u);
}

}  // namespace
}  // namespace mvskel::sim
