#include <stdexcept>

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "mvskel/sim/frame_truth.hpp"
#include "mvskel/sim/mesh.hpp"

namespace mvskel::sim {
namespace {

// A camera at the origin looking along world +y (so camera z = world y), QHD Kinect preset.
RigCamera test_camera() {
  RigCamera cam;
  cam.name = "c0";
  cam.calib = kinect_v2_preset();
  cam.T_world_colour = look_at(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0));
  return cam;
}

ColourView blank_view(const RigCamera& cam) {
  ColourView v;
  v.instance = cv::Mat::zeros(cam.calib.colour.height_px, cam.calib.colour.width_px, CV_16UC1);
  v.part = cv::Mat::zeros(v.instance.size(), CV_8UC1);
  return v;
}

PersonPose person_at(int id, const Eigen::Vector3d& centre) {
  PersonPose p;
  p.person_id = id;
  for (int i = 0; i < kNumJoints; ++i) p.p_world_m[i] = centre + Eigen::Vector3d(0.01 * i, 0, 0.02 * i);
  return p;
}

}  // namespace

TEST(FrameTruth, ProjectionsMatchTheCameraModel) {
  const RigCamera cam = test_camera();
  const PersonPose pose = person_at(0, {0, 3, 0});
  const FrameTruth t = make_frame_truth(cam, 2, 7, 1.5, std::span(&pose, 1), blank_view(cam));
  ASSERT_EQ(t.people.size(), 1u);
  EXPECT_EQ(t.camera_index, 2);
  EXPECT_EQ(t.frame_index, 7u);
  const Eigen::Vector3d p_c = cam.T_world_colour.inverse() * pose.p_world_m[3];
  EXPECT_NEAR(t.people[0].p_colour_m[3].z(), 3.0, 1e-12);
  EXPECT_TRUE(t.people[0].uv_colour_px[3].isApprox(project(cam.calib.colour, p_c)));
  const Eigen::Vector3d p_d = cam.T_world_depth().inverse() * pose.p_world_m[3];
  EXPECT_TRUE(t.people[0].uv_depth_px[3].isApprox(project(cam.calib.depth, p_d)));
}

// Colour and depth captured at different instants: everything but uv_depth_px follows the colour
// stamp's pose, uv_depth_px the depth stamp's.
TEST(FrameTruth, DepthProjectionsComeFromThePoseAtTheDepthStamp) {
  const RigCamera cam = test_camera();
  const PersonPose at_colour = person_at(3, {0, 3, 0});
  const PersonPose at_depth = person_at(3, {0.05, 3, 0});  // 5 cm to the side, ~6 depth pixels
  const FrameTruth t = make_frame_truth(cam, 0, 0, CapturePoses{2.0, std::span(&at_colour, 1), std::span(&at_depth, 1)},
                                        blank_view(cam));
  ASSERT_EQ(t.people.size(), 1u);
  EXPECT_EQ(t.stamp_s, 2.0);
  const Isometry3 T_colour_world = cam.T_world_colour.inverse(), T_depth_world = cam.T_world_depth().inverse();
  for (int j = 0; j < kNumJoints; ++j) {
    const PersonView& pv = t.people[0];
    EXPECT_EQ(pv.p_world_m[j], at_colour.p_world_m[j]);
    EXPECT_TRUE(pv.uv_colour_px[j].isApprox(project(cam.calib.colour, T_colour_world * at_colour.p_world_m[j])));
    const Eigen::Vector2d at_depth_stamp = project(cam.calib.depth, T_depth_world * at_depth.p_world_m[j]);
    const Eigen::Vector2d at_colour_stamp = project(cam.calib.depth, T_depth_world * at_colour.p_world_m[j]);
    EXPECT_LT((pv.uv_depth_px[j] - at_depth_stamp).norm(), 1e-9) << joint_name(static_cast<Joint>(j));
    EXPECT_GT((pv.uv_depth_px[j] - at_colour_stamp).norm(), 3.0) << joint_name(static_cast<Joint>(j));
  }
  // A person without a depth-stamp pose is a caller error.
  const PersonPose other = person_at(4, {0, 3, 0});
  EXPECT_THROW(make_frame_truth(cam, 0, 0, CapturePoses{2.0, std::span(&at_colour, 1), std::span(&other, 1)},
                                blank_view(cam)),
               std::invalid_argument);
}

TEST(FrameTruth, VisibilityFollowsTheLabelImages) {
  const RigCamera cam = test_camera();
  ColourView view = blank_view(cam);
  PersonPose pose = person_at(4, {0, 3, 0});
  pose.p_world_m[index(Joint::Head)] = {0, -1, 0};  // behind the camera
  const FrameTruth probe = make_frame_truth(cam, 0, 0, 0, std::span(&pose, 1), view);
  const auto pixel = [&](Joint j) {
    const Eigen::Vector2d uv = probe.people[0].uv_colour_px[index(j)];
    return cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
  };
  // Elbow on its own forearm: visible. Wrist on own torso: self-occluded. Knee on person 9: occluded.
  view.instance.at<std::uint16_t>(pixel(Joint::RElbow)) = 5;
  view.part.at<std::uint8_t>(pixel(Joint::RElbow)) = static_cast<std::uint8_t>(BodyPart::RForearm);
  view.instance.at<std::uint16_t>(pixel(Joint::RWrist)) = 5;
  view.part.at<std::uint8_t>(pixel(Joint::RWrist)) = static_cast<std::uint8_t>(BodyPart::Torso);
  view.instance.at<std::uint16_t>(pixel(Joint::RKnee)) = 10;
  view.part.at<std::uint8_t>(pixel(Joint::RKnee)) = static_cast<std::uint8_t>(BodyPart::RShin);

  const FrameTruth t = make_frame_truth(cam, 0, 0, 0, std::span(&pose, 1), view);
  const auto& vis = t.people[0].visibility;
  EXPECT_EQ(vis[index(Joint::Head)], Visibility::OutOfView);
  EXPECT_EQ(vis[index(Joint::RElbow)], Visibility::Visible);
  EXPECT_EQ(vis[index(Joint::RWrist)], Visibility::SelfOccluded);
  EXPECT_EQ(vis[index(Joint::RKnee)], Visibility::OccludedByOther);
  EXPECT_EQ(vis[index(Joint::LKnee)], Visibility::OccludedByOther);  // room pixel
  EXPECT_EQ(t.people[0].mask_area_px, 2);
}

}  // namespace mvskel::sim
