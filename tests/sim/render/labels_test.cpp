// Instance and body-part labels are exact for known boxes: wherever every ray within a pixel's
// neighbourhood hits the same box first, the pixel carries that box's person id + 1 and part;
// wherever none hits a box, it carries 0. Checked in the distorted Kinect depth view and the
// colour view, with one box occluding another.
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "test_meshes.hpp"

namespace mvskel::sim::render {
namespace {

struct LabelledBox {
  test::TestBox box;
  int person_id;
};

// The box seen first along the ray, as an index into `boxes`, or -1.
int first_hit(const std::vector<LabelledBox>& boxes, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  int best = -1;
  double best_t = 1e300;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (auto t = boxes[i].box.hit(origin, direction); t && *t < best_t) {
      best_t = *t;
      best = static_cast<int>(i);
    }
  return best;
}

struct LabelCheck {
  int certain_inside = 0, certain_outside = 0, wrong = 0;
  std::vector<int> pixels_per_box;
};

// Pixels whose ray and the 8 rays one pixel away agree on the first box hit (or on no hit) must
// carry exactly that label; the others, on a silhouette, are not judged.
LabelCheck check_labels(const core::PinholeCamera& cam, const core::Isometry3& T_world_camera,
                        const std::vector<LabelledBox>& boxes, const cv::Mat& instance, const cv::Mat& part) {
  LabelCheck c;
  c.pixels_per_box.assign(boxes.size(), 0);
  const Eigen::Vector3d origin = T_world_camera.translation();
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u) {
      const int centre = first_hit(boxes, origin, test::pixel_ray_world(cam, T_world_camera, u, v));
      bool agree = true;
      for (int dv = -1; dv <= 1 && agree; ++dv)
        for (int du = -1; du <= 1 && agree; ++du)
          agree = first_hit(boxes, origin, test::pixel_ray_world(cam, T_world_camera, u + du, v + dv)) == centre;
      const int got_instance = instance.at<std::uint16_t>(v, u);
      const int got_part = part.at<std::uint8_t>(v, u);
      if (centre >= 0) ++c.pixels_per_box[static_cast<std::size_t>(centre)];
      if (!agree) continue;
      if (centre < 0) {
        ++c.certain_outside;
        if (got_instance != 0 || got_part != 0) ++c.wrong;
      } else {
        ++c.certain_inside;
        const LabelledBox& b = boxes[static_cast<std::size_t>(centre)];
        if (got_instance != b.person_id + 1 || got_part != static_cast<int>(b.box.part)) ++c.wrong;
      }
    }
  return c;
}

// Person 3: a forearm-labelled box with a hand-labelled box below it; person 0: a torso-labelled
// box behind, partly hidden by person 3.
std::vector<LabelledBox> scene_boxes(const core::Isometry3& T_world_camera) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.3, 0.93).normalized()).toRotationMatrix();
  std::vector<LabelledBox> boxes(3);
  boxes[0].box = {T_world_camera * Eigen::Vector3d(-0.15, -0.1, 2.0), T_world_camera.linear() * R,
                  {0.12, 0.08, 0.1}, {200, 30, 30}, core::BodyPart::LForearm};
  boxes[0].person_id = 3;
  boxes[1].box = {T_world_camera * Eigen::Vector3d(-0.15, 0.15, 2.0), T_world_camera.linear() * R,
                  {0.08, 0.06, 0.08}, {230, 180, 150}, core::BodyPart::LHand};
  boxes[1].person_id = 3;
  boxes[2].box = {T_world_camera * Eigen::Vector3d(0.15, 0.0, 3.0), T_world_camera.linear(),
                  {0.3, 0.4, 0.15}, {40, 90, 170}, core::BodyPart::Torso};
  boxes[2].person_id = 0;
  return boxes;
}

std::vector<TriangleMesh> person_meshes(const std::vector<LabelledBox>& boxes) {
  std::vector<TriangleMesh> meshes(2);  // [0]: person 3, [1]: person 0
  for (const auto& b : boxes) test::add_box(meshes[b.person_id == 3 ? 0 : 1], b.box);
  return meshes;
}

class Labels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<Renderer>(); }
  static void TearDownTestSuite() { renderer_.reset(); }
  static std::unique_ptr<Renderer> renderer_;
};
std::unique_ptr<Renderer> Labels::renderer_;

TEST_F(Labels, DepthViewLabelsAreExactAwayFromSilhouettes) {
  const core::KinectCalibration kinect = core::kinect_v2_preset();
  const core::Isometry3 T_world_depth = core::look_at({1.0, 0.5, 1.3}, {-1.0, 2.0, 1.0});
  const auto boxes = scene_boxes(T_world_depth);
  const auto meshes = person_meshes(boxes);
  const PersonMeshRef people[] = {{3, &meshes[0]}, {0, &meshes[1]}};
  renderer_->set_scene_meshes({});
  DepthView view;
  renderer_->render_depth(kinect.depth, T_world_depth, people, view);
  const LabelCheck c = check_labels(kinect.depth, T_world_depth, boxes, view.instance, view.part);
  EXPECT_EQ(c.wrong, 0);
  for (int n : c.pixels_per_box) EXPECT_GT(n, 300);  // each box, the occluded one too, is visible
  EXPECT_GT(c.certain_inside, 2000);
  EXPECT_GT(c.certain_outside, 150000);
}

TEST_F(Labels, ColourViewLabelsAreExactAndInsideTheProjectedCorners) {
  const core::KinectCalibration kinect = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  const core::Isometry3 T_world_colour = core::look_at({-0.4, -0.8, 1.5}, {1.5, 1.0, 1.2});
  const auto boxes = scene_boxes(T_world_colour);
  const auto meshes = person_meshes(boxes);
  const PersonMeshRef people[] = {{3, &meshes[0]}, {0, &meshes[1]}};
  renderer_->set_scene_meshes({});
  ColourView view;
  renderer_->render_colour(kinect.colour, T_world_colour, people, view);
  const LabelCheck c = check_labels(kinect.colour, T_world_colour, boxes, view.instance, view.part);
  EXPECT_EQ(c.wrong, 0);
  for (int n : c.pixels_per_box) EXPECT_GT(n, 1000);
  // Person 3's pixels lie within the projections of its boxes' corners (core::project), give or
  // take the half pixel of a rasterised edge.
  double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
  for (int i = 0; i < 2; ++i)
    for (const Eigen::Vector3d& p : boxes[static_cast<std::size_t>(i)].box.corners()) {
      const Eigen::Vector2d uv = core::project(kinect.colour, T_world_colour.inverse() * p);
      u_min = std::min(u_min, uv.x()), u_max = std::max(u_max, uv.x());
      v_min = std::min(v_min, uv.y()), v_max = std::max(v_max, uv.y());
    }
  int labelled = 0, outside = 0;
  for (int v = 0; v < view.instance.rows; ++v)
    for (int u = 0; u < view.instance.cols; ++u)
      if (view.instance.at<std::uint16_t>(v, u) == 4) {
        ++labelled;
        if (u < u_min - 0.5 || u > u_max + 0.5 || v < v_min - 0.5 || v > v_max + 0.5) ++outside;
      }
  EXPECT_GT(labelled, 2000);
  EXPECT_EQ(outside, 0);
  // The depth of a labelled pixel is that box's: nothing of person 0 bleeds in front of person 3.
  EXPECT_EQ(cv::countNonZero(view.depth_m > 0), cv::countNonZero(view.instance > 0));
}

}  // namespace
}  // namespace mvskel::sim::render
