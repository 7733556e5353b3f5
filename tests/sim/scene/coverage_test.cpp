// Floor coverage of `mvskel check`: which floor points a depth camera sees.
#include <cmath>

#include <gtest/gtest.h>

#include "mvskel/sim/scene/coverage.hpp"
#include "scene_test_util.hpp"

namespace mvskel::sim::scene {
namespace {

// One distortion-free 512x424 depth camera (f = 365.456 px) 3 m above the centre of a 6 x 6 m
// room, looking straight down.
Scene down_looking_camera(double max_range_m = 4.5) {
  return test::parse(
      "room: {size_m: [6, 6], wall_height_m: 3.2}\n"
      "cameras:\n  - name: D\n    model:\n"
      "      colour: {width_px: 960, height_px: 540, fx_px: 540, fy_px: 540, cx_px: 479.5, cy_px: 269.5}\n"
      "      depth: {width_px: 512, height_px: 424, fx_px: 365.456, fy_px: 365.456, cx_px: 256, cy_px: 212}\n"
      "      T_colour_depth: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n"
      "    pose: {position: [0, 0, 3], look_at: [0, 0, 0], up: [0, 1, 0]}\n"
      "    sensor: {depth: {max_range_m: " + std::to_string(max_range_m) + "}}\n");
}

TEST(Coverage, ADownLookingCameraSeesItsAnalyticFootprint) {
  const Scene s = down_looking_camera();
  // At 3 m the image covers 512 * 3 / f by 424 * 3 / f metres: 4.203 x 3.481 m = 14.63 m^2 of 36.
  const double f = 365.456;
  const double expected_floor = (512 * 3 / f) * (424 * 3 / f) / 36.0;
  const double expected_chest = (512 * 1.7 / f) * (424 * 1.7 / f) / 36.0;  // 1.3 m up: 1.7 m away
  const auto rows = scene::floor_coverage(s, {0.0, 1.3}, 0.1);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].cells, 3600);
  EXPECT_NEAR(rows[0].share(1), expected_floor, 0.01);
  EXPECT_NEAR(rows[1].share(1), expected_chest, 0.01);
  EXPECT_EQ(rows[0].share(2), 0.0);  // one camera
}

TEST(Coverage, DepthRangeLimitsWhatIsSeen) {
  const Scene s = down_looking_camera(2.5);  // the floor is 3 m away: out of range
  EXPECT_FALSE(scene::depth_camera_sees(s.cameras[0], {0, 0, 0}));
  EXPECT_TRUE(scene::depth_camera_sees(s.cameras[0], {0, 0, 1.3}));
  EXPECT_FALSE(scene::depth_camera_sees(s.cameras[0], {0, 0, 2.7}));  // 0.3 m: closer than 0.5 m
  EXPECT_EQ(scene::floor_coverage(s, {0.0}, 0.1)[0].share(1), 0.0);
}

TEST(Coverage, PointsBehindOrBesideTheCameraAreNotSeen) {
  const Scene s = down_looking_camera();
  const SceneCamera& cam = s.cameras[0];
  EXPECT_TRUE(scene::depth_camera_sees(cam, {0.5, 0.5, 0}));
  EXPECT_FALSE(scene::depth_camera_sees(cam, {2.9, 0, 0}));  // beyond the half-width of 2.1 m
  EXPECT_FALSE(scene::depth_camera_sees(cam, {0, 0, 3.5}));  // behind
}

TEST(Coverage, AFoldingLensDoesNotBringFarPointsIntoTheImage) {
  // Strong barrel distortion x_d = r - 0.3 r^3 peaks at r = 1.054 and then turns back: rays far
  // outside the field of view land inside the image again. 400 px / f = 0.547 half-width is below
  // the peak (0.703), so the lens is invertible over the image and the scene accepts it.
  const Scene s = test::parse(
      "cameras:\n  - name: B\n    model:\n"
      "      colour: {width_px: 960, height_px: 540, fx_px: 540, fy_px: 540, cx_px: 479.5, cy_px: 269.5}\n"
      "      depth: {width_px: 400, height_px: 300, fx_px: 365.456, fy_px: 365.456, cx_px: 200, cy_px: 150,\n"
      "              distortion: [-0.3, 0, 0, 0, 0]}\n"
      "      T_colour_depth: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n"
      "    pose: {position: [0, 0, 1.5], look_at: [1, 0, 1.5]}\n"
      "    sensor: {depth: {max_range_m: 100}}\n");
  const SceneCamera& cam = s.cameras[0];
  // The last visible ray: r - 0.3 r^3 = 200 / f on the rising branch, by bisection.
  const double edge = 200.0 / 365.456;
  double lo = 0, hi = 1.054;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid - 0.3 * mid * mid * mid < edge ? lo : hi) = mid;
  }
  const double r_max = lo;
  const core::Isometry3 T_world_depth = cam.T_world_colour * cam.calib.T_colour_depth;
  bool folds = false;
  for (double r = 0.01; r < 3.0; r += 0.01) {
    if (std::abs(r - r_max) < 0.005) continue;  // the edge pixel itself
    const Eigen::Vector3d p_depth(r * 2.0, 0, 2.0);  // x/z = r, on the principal row
    folds = folds || (r > r_max && cam.calib.depth.contains(core::project(cam.calib.depth, p_depth)));
    EXPECT_EQ(scene::depth_camera_sees(cam, T_world_depth * p_depth), r < r_max) << "x/z = " << r;
  }
  EXPECT_TRUE(folds) << "the lens should fold for this test to mean anything";
}

TEST(Coverage, FourCornerCamerasSeeTheRoomCentreTogether) {
  const Scene s = test::parse(
      "room: {size_m: [5, 5], wall_height_m: 2.8}\ncameras:\n"
      "  - {name: C0, pose: {position: [-2.3, -2.3, 2.4], look_at: [0, 0, 1]}}\n"
      "  - {name: C1, pose: {position: [2.3, -2.3, 2.4], look_at: [0, 0, 1]}}\n"
      "  - {name: C2, pose: {position: [2.3, 2.3, 2.4], look_at: [0, 0, 1]}}\n"
      "  - {name: C3, pose: {position: [-2.3, 2.3, 2.4], look_at: [0, 0, 1]}}\n");
  EXPECT_EQ(scene::cameras_seeing(s, {0, 0, 1.3}), 4);
  EXPECT_EQ(scene::cameras_seeing(s, {0, 0, 0}), 4);
  // Right under a camera nothing sees the floor: C0 looks away from its own corner.
  EXPECT_EQ(scene::cameras_seeing(s, {-2.4, -2.4, 0}), 0);
}

}  // namespace
}  // namespace mvskel::sim::scene
