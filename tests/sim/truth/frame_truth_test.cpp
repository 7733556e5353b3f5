#include <stdexcept>

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "mvskel/sim/mesh.hpp"
#include "mvskel/sim/truth/frame_truth.hpp"

namespace mvskel::sim::truth {
namespace {

// A camera at the origin looking along world +y (so camera z = world y), QHD Kinect preset.
core::RigCamera test_camera() {
  core::RigCamera cam;
  cam.name = "c0";
  cam.calib = core::kinect_v2_preset();
  cam.T_world_colour = core::look_at(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0));
  return cam;
}

render::ColourView blank_view(const core::RigCamera& cam) {
  render::ColourView v;
  v.instance = cv::Mat::zeros(cam.calib.colour.height_px, cam.calib.colour.width_px, CV_16UC1);
  v.part = cv::Mat::zeros(v.instance.size(), CV_8UC1);
  return v;
}

core::PersonPose person_at(int id, const Eigen::Vector3d& centre) {
  core::PersonPose p;
  p.person_id = id;
  for (int i = 0; i < core::kNumJoints; ++i) p.p_world_m[i] = centre + Eigen::Vector3d(0.01 * i, 0, 0.02 * i);
  return p;
}

}  // namespace

TEST(FrameTruth, ProjectionsMatchTheCameraModel) {
  const core::RigCamera cam = test_camera();
  const core::PersonPose pose = person_at(0, {0, 3, 0});
  const core::FrameTruth t = make_frame_truth(cam, 2, 7, 1.5, std::span(&pose, 1), blank_view(cam));
  ASSERT_EQ(t.people.size(), 1u);
  EXPECT_EQ(t.camera_index, 2);
  EXPECT_EQ(t.frame_index, 7u);
  const Eigen::Vector3d p_c = cam.T_world_colour.inverse() * pose.p_world_m[3];
  EXPECT_NEAR(t.people[0].p_colour_m[3].z(), 3.0, 1e-12);
  EXPECT_TRUE(t.people[0].uv_colour_px[3].isApprox(core::project(cam.calib.colour, p_c)));
  const Eigen::Vector3d p_d = cam.T_world_depth().inverse() * pose.p_world_m[3];
  EXPECT_TRUE(t.people[0].uv_depth_px[3].isApprox(core::project(cam.calib.depth, p_d)));
}

// Colour and depth captured at different instants: everything but uv_depth_px follows the colour
// stamp's pose, uv_depth_px the depth stamp's.
TEST(FrameTruth, DepthProjectionsComeFromThePoseAtTheDepthStamp) {
  const core::RigCamera cam = test_camera();
  const core::PersonPose at_colour = person_at(3, {0, 3, 0});
  const core::PersonPose at_depth = person_at(3, {0.05, 3, 0});  // 5 cm to the side, ~6 depth pixels
  const core::FrameTruth t = make_frame_truth(
      cam, 0, 0, CapturePoses{2.0, std::span(&at_colour, 1), std::span(&at_depth, 1)}, blank_view(cam));
  ASSERT_EQ(t.people.size(), 1u);
  EXPECT_EQ(t.stamp_s, 2.0);
  const core::Isometry3 T_colour_world = cam.T_world_colour.inverse(), T_depth_world = cam.T_world_depth().inverse();
  for (int j = 0; j < core::kNumJoints; ++j) {
    const core::PersonView& pv = t.people[0];
    EXPECT_EQ(pv.p_world_m[j], at_colour.p_world_m[j]);
    EXPECT_TRUE(pv.uv_colour_px[j].isApprox(core::project(cam.calib.colour, T_colour_world * at_colour.p_world_m[j])));
    const Eigen::Vector2d at_depth_stamp = core::project(cam.calib.depth, T_depth_world * at_depth.p_world_m[j]);
    const Eigen::Vector2d at_colour_stamp = core::project(cam.calib.depth, T_depth_world * at_colour.p_world_m[j]);
    EXPECT_LT((pv.uv_depth_px[j] - at_depth_stamp).norm(), 1e-9) << core::joint_name(static_cast<core::Joint>(j));
    EXPECT_GT((pv.uv_depth_px[j] - at_colour_stamp).norm(), 3.0) << core::joint_name(static_cast<core::Joint>(j));
  }
  // A person without a depth-stamp pose is a caller error.
  const core::PersonPose other = person_at(4, {0, 3, 0});
  EXPECT_THROW(make_frame_truth(cam, 0, 0, CapturePoses{2.0, std::span(&at_colour, 1), std::span(&other, 1)},
                                blank_view(cam)),
               std::invalid_argument);
}

TEST(FrameTruth, VisibilityFollowsTheLabelImages) {
  const core::RigCamera cam = test_camera();
  render::ColourView view = blank_view(cam);
  core::PersonPose pose = person_at(4, {0, 3, 0});
  pose.p_world_m[core::index(core::Joint::Head)] = {0, -1, 0};  // behind the camera
  const core::FrameTruth probe = make_frame_truth(cam, 0, 0, 0, std::span(&pose, 1), view);
  const auto pixel = [&](core::Joint j) {
    const Eigen::Vector2d uv = probe.people[0].uv_colour_px[core::index(j)];
    return cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
  };
  // Elbow on its own forearm: visible. Wrist on own torso: self-occluded. Knee on person 9: occluded.
  view.instance.at<std::uint16_t>(pixel(core::Joint::RElbow)) = 5;
  view.part.at<std::uint8_t>(pixel(core::Joint::RElbow)) = static_cast<std::uint8_t>(core::BodyPart::RForearm);
  view.instance.at<std::uint16_t>(pixel(core::Joint::RWrist)) = 5;
  view.part.at<std::uint8_t>(pixel(core::Joint::RWrist)) = static_cast<std::uint8_t>(core::BodyPart::Torso);
  view.instance.at<std::uint16_t>(pixel(core::Joint::RKnee)) = 10;
  view.part.at<std::uint8_t>(pixel(core::Joint::RKnee)) = static_cast<std::uint8_t>(core::BodyPart::RShin);

  const core::FrameTruth t = make_frame_truth(cam, 0, 0, 0, std::span(&pose, 1), view);
  const auto& vis = t.people[0].visibility;
  EXPECT_EQ(vis[core::index(core::Joint::Head)], core::Visibility::OutOfView);
  EXPECT_EQ(vis[core::index(core::Joint::RElbow)], core::Visibility::Visible);
  EXPECT_EQ(vis[core::index(core::Joint::RWrist)], core::Visibility::SelfOccluded);
  EXPECT_EQ(vis[core::index(core::Joint::RKnee)], core::Visibility::OccludedByOther);
  EXPECT_EQ(vis[core::index(core::Joint::LKnee)], core::Visibility::OccludedByOther);  // room pixel
  EXPECT_EQ(t.people[0].mask_area_px, 2);
}

}  // namespace mvskel::sim::truth
