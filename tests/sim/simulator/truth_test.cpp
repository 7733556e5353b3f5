// Ground truth agrees with what was rendered and measured: visible joints lie on their person's
// mask, measured depth at a visible joint is the body surface just in front of it, and the
// colour/depth stamps are the ones the clock gave.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "sim_test_util.hpp"

namespace mvskel::sim::simulator {
namespace {

cv::Point floor_px(const Eigen::Vector2d& uv) {
  return {static_cast<int>(std::floor(uv.x())), static_cast<int>(std::floor(uv.y()))};
}
bool inside(const cv::Mat& m, cv::Point p) { return p.x >= 0 && p.y >= 0 && p.x < m.cols && p.y < m.rows; }

TEST(SimulatorTruth, VisibleJointsLieOnTheirPersonsInstanceMask) {
  SimulatorOptions o;
  o.max_frames_per_camera = 4;
  Simulator simulator(test::TinyScene{}.parse(), o);
  int visible = 0, in_view = 0;
  SimulatedCapture c;
  while (simulator.next(c)) {
    const core::RigCamera& cam = simulator.true_rig().cameras[static_cast<std::size_t>(c.frame.camera_index)];
    const cv::Mat& instance = c.truth.instance_colour;
    ASSERT_EQ(instance.type(), CV_16UC1);
    ASSERT_EQ(instance.cols, cam.calib.colour.width_px);
    ASSERT_EQ(instance.rows, cam.calib.colour.height_px);
    ASSERT_EQ(c.truth.people.size(), 1u);
    for (const core::PersonView& pv : c.truth.people) {
      const auto id = static_cast<std::uint16_t>(pv.person_id + 1);
      EXPECT_EQ(pv.mask_area_px, cv::countNonZero(instance == id));
      for (int j = 0; j < core::kNumJoints; ++j) {
        const bool projects_inside = pv.p_colour_m[j].z() > 0 && cam.calib.colour.contains(pv.uv_colour_px[j]);
        EXPECT_EQ(pv.visibility[j] == core::Visibility::OutOfView, !projects_inside)
            << core::joint_name(static_cast<core::Joint>(j));
        if (projects_inside) ++in_view;
        if (pv.visibility[j] != core::Visibility::Visible) continue;
        ++visible;
        const cv::Point px = floor_px(pv.uv_colour_px[j]);
        ASSERT_TRUE(inside(instance, px));
        EXPECT_EQ(instance.at<std::uint16_t>(px), id)
            << core::joint_name(static_cast<core::Joint>(j)) << " of person " << pv.person_id
            << " marked visible off its mask in " << c.frame.camera_name << " frame " << c.frame.frame_index;
      }
    }
  }
  std::printf("joints in view: %d, visible: %d\n", in_view, visible);
  // Non-trivial: the person stands in both cameras' views, most joints facing one of them.
  EXPECT_GE(in_view, 4 * core::kNumJoints);
  EXPECT_GT(visible, 4 * core::kNumJoints / 2) << "too few visible joints for the check to mean anything";
}

// With the ideal sensor, depth measured at a visible joint's pixel is the body surface in front of
// it: nearer than the joint, but within a body's half-thickness (0.3 m is generous).
TEST(SimulatorTruth, IdealDepthAtVisibleJointsIsTheBodySurfaceInFrontOfThem) {
  test::TinyScene s;
  s.defaults = "  sensor: ideal\n";
  SimulatorOptions o;
  o.max_frames_per_camera = 4;
  Simulator simulator(s.parse(), o);
  int depth_checked = 0, depth_visible = 0, registered_checked = 0, registered_visible = 0;
  double worst_depth_gap_m = 0, worst_registered_gap_m = 0;  // joint z minus measured z
  SimulatedCapture c;
  while (simulator.next(c)) {
    const core::RigCamera& cam = simulator.true_rig().cameras[static_cast<std::size_t>(c.frame.camera_index)];
    const core::Isometry3 T_depth_world = cam.T_world_depth().inverse();
    for (const core::PersonView& pv : c.truth.people) {
      const auto id = static_cast<std::uint16_t>(pv.person_id + 1);
      for (int j = 0; j < core::kNumJoints; ++j) {
        if (pv.visibility[j] != core::Visibility::Visible) continue;
        const std::string name(core::joint_name(static_cast<core::Joint>(j)));

        // Depth image: visibility is the colour view's, and the depth camera sits 5 cm aside at a
        // lower resolution, so a joint at the silhouette may miss the person there; only pixels
        // that show this person in the depth labels are compared.
        ++depth_visible;
        const cv::Point pd = floor_px(pv.uv_depth_px[j]);
        if (inside(c.depth_instance, pd) && c.depth_instance.at<std::uint16_t>(pd) == id) {
          ++depth_checked;
          const double z_joint = (T_depth_world * pv.p_world_m[j]).z();
          const double z_measured = c.frame.depth_m.at<float>(pd);
          worst_depth_gap_m = std::max(worst_depth_gap_m, z_joint - z_measured);
          EXPECT_LT(z_measured, z_joint) << name;
          EXPECT_GT(z_measured, z_joint - 0.3) << name;
        }

        // Registered depth at the colour projection, against the colour-camera z.
        ++registered_visible;
        const cv::Point pc = floor_px(pv.uv_colour_px[j]);
        const double z_registered = c.frame.registered_depth_m.at<float>(pc);
        if (z_registered > 0) {
          ++registered_checked;
          worst_registered_gap_m = std::max(worst_registered_gap_m, pv.p_colour_m[j].z() - z_registered);
          EXPECT_LT(z_registered, pv.p_colour_m[j].z()) << name;
          EXPECT_GT(z_registered, pv.p_colour_m[j].z() - 0.3) << name;
        }
      }
    }
  }
  std::printf("visible joints: %d; on the person in the depth image: %d (worst gap %.3f m); with registered "
              "depth: %d (worst gap %.3f m)\n",
              depth_visible, depth_checked, worst_depth_gap_m, registered_checked, worst_registered_gap_m);
  ASSERT_GT(depth_visible, 0);
  EXPECT_GE(depth_checked, depth_visible * 8 / 10) << "visible joints rarely land on the person in the depth image";
  EXPECT_GE(registered_checked, registered_visible * 8 / 10) << "registered depth missing at visible joints";
}

// The colour image is captured colour_depth_offset_s after the depth image; truth (all but
// uv_depth_px, see the next test) is sampled at the colour stamp, and the depth image is rendered
// at the depth stamp (unchanged by the offset).
TEST(SimulatorTruth, ColourDepthOffsetSeparatesTheStampsAndTruthFollowsColour) {
  test::TinyScene s;
  s.duration_s = 0.5;
  const scene::Scene together = s.parse();
  s.defaults = "  clock: {colour_depth_offset_s: 0.04}\n";
  const scene::Scene apart = s.parse();

  SimulatorOptions o;
  o.max_frames_per_camera = 3;
  Simulator simulator(apart, o);
  const auto same_time = test::run_all(together, o);
  std::size_t i = 0;
  int colour_differs = 0;
  SimulatedCapture c;
  while (simulator.next(c)) {
    ASSERT_LT(i, same_time.size());
    const SimulatedCapture& ref = same_time[i++];
    EXPECT_NEAR(c.frame.colour_stamp_s - c.frame.stamp_s, 0.04, 1e-12);
    EXPECT_EQ(c.truth.stamp_s, c.frame.colour_stamp_s);
    EXPECT_EQ(c.frame.stamp_s, ref.frame.stamp_s);
    const auto poses = simulator.poses_at(c.frame.colour_stamp_s);
    ASSERT_EQ(poses.size(), c.truth.people.size());
    for (std::size_t p = 0; p < poses.size(); ++p)
      for (int j = 0; j < core::kNumJoints; ++j) EXPECT_EQ(c.truth.people[p].p_world_m[j], poses[p].p_world_m[j]);
    // Depth: same stamp, same camera and frame index => the same rendering and the same noise.
    EXPECT_TRUE(test::same_bytes(c.depth_instance, ref.depth_instance));
    EXPECT_TRUE(test::same_bytes(c.frame.depth_m, ref.frame.depth_m));
    if (!test::same_bytes(c.truth.instance_colour, ref.truth.instance_colour)) ++colour_differs;
  }
  EXPECT_EQ(i, same_time.size());
  EXPECT_GT(colour_differs, 0) << "colour should be rendered 40 ms later, with the person moved";
}

// Depth captured 10 ms before colour: the depth-image projections are those of the pose at the
// depth stamp (the instant the depth image shows), not at the colour stamp the rest of the truth
// is sampled at.
TEST(SimulatorTruth, DepthImageProjectionsFollowTheDepthStamp) {
  test::TinyScene s;
  s.duration_s = 0.5;
  s.defaults = "  clock: {colour_depth_offset_s: 0.01}\n";
  // Both cameras start 0.2 s in, clear of the clip's first frame (a reference pose the motion jumps from).
  s.cameras =
      "  - name: C0\n"
      "    pose: {position: [-2.3, -2.3, 2.4], look_at: [0, 0, 1]}\n"
      "    clock: {offset_s: 0.2}\n"
      "  - name: C2\n"
      "    pose: {position: [2.3, 2.3, 2.4], look_at: [0, 0, 1]}\n"
      "    clock: {offset_s: 0.217}\n";
  SimulatorOptions o;
  o.max_frames_per_camera = 2;
  Simulator simulator(s.parse(), o);
  int joints = 0, moved = 0;
  double largest_motion_px = 0;
  SimulatedCapture c;
  while (simulator.next(c)) {
    const core::RigCamera& cam = simulator.true_rig().cameras[static_cast<std::size_t>(c.frame.camera_index)];
    const core::Isometry3 T_depth_world = cam.T_world_depth().inverse();
    ASSERT_NEAR(c.frame.colour_stamp_s - c.frame.stamp_s, 0.01, 1e-12);
    const auto at_depth = simulator.poses_at(c.frame.stamp_s);
    const auto at_colour = simulator.poses_at(c.frame.colour_stamp_s);
    ASSERT_EQ(at_depth.size(), c.truth.people.size());
    for (std::size_t p = 0; p < at_depth.size(); ++p) {
      const core::PersonView& pv = c.truth.people[p];
      for (int j = 0; j < core::kNumJoints; ++j) {
        EXPECT_EQ(pv.p_world_m[j], at_colour[p].p_world_m[j]);
        const Eigen::Vector3d p_d = T_depth_world * at_depth[p].p_world_m[j];
        ASSERT_GT(p_d.z(), 0.1);
        const Eigen::Vector2d expected = core::project(cam.calib.depth, p_d);
        EXPECT_LT((pv.uv_depth_px[j] - expected).norm(), 1e-9)
            << core::joint_name(static_cast<core::Joint>(j)) << " in " << c.frame.camera_name << " frame "
            << c.frame.frame_index;
        const double motion_px =
            (core::project(cam.calib.depth, T_depth_world * at_colour[p].p_world_m[j]) - expected).norm();
        largest_motion_px = std::max(largest_motion_px, motion_px);
        ++joints;
        if (motion_px > 0.05) ++moved;
      }
    }
  }
  std::printf("joints: %d, moved > 0.05 depth px in 10 ms: %d (largest %.3f px)\n", joints, moved, largest_motion_px);
  // The check separates the stamps only if the person moves between them.
  EXPECT_GT(moved, joints / 4);
}

}  // namespace
}  // namespace mvskel::sim::simulator
