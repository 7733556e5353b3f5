// The CNN backends end to end on a drawn person (filled limbs in clothes and skin colours on a
// wall and floor; the renderer's frames of the default scene come later). Checks the whole chain:
// letterbox, RGB order, value range, decoding, mapping back to pixels, COCO -> 15 joints, and
// left/right. The drawing's joint positions are where its limbs meet, not anatomical joints, hence
// a tolerance of 10 % of the figure's height. Skips without the `make models` cache.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "model_fixture.hpp"
#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

struct Figure {
  cv::Mat bgr;
  core::JointArray<Eigen::Vector2d> joints_px{};  // Chest unused
  double height_px = 0.0;
};

// A person facing the camera (their right on the image's left), `scale` 1 = ~410 px tall.
Figure draw_figure(cv::Size size, double scale, double centre_x) {
  Figure f;
  f.bgr = cv::Mat(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    f.bgr.row(y).setTo(y < size.height * 0.7 ? cv::Scalar(200, 205, 210) : cv::Scalar(70, 90, 110));
  const auto at = [&](double x, double y) { return Eigen::Vector2d(centre_x + x * scale, 120 + y * scale); };
  auto& j = f.joints_px;
  j[core::index(core::Joint::Head)] = at(0, 0);
  j[core::index(core::Joint::Neck)] = at(0, 40);
  j[core::index(core::Joint::RShoulder)] = at(-40, 50);
  j[core::index(core::Joint::LShoulder)] = at(40, 50);
  j[core::index(core::Joint::RElbow)] = at(-55, 120);
  j[core::index(core::Joint::LElbow)] = at(55, 120);
  j[core::index(core::Joint::RWrist)] = at(-60, 185);
  j[core::index(core::Joint::LWrist)] = at(60, 185);
  j[core::index(core::Joint::RHip)] = at(-25, 190);
  j[core::index(core::Joint::LHip)] = at(25, 190);
  j[core::index(core::Joint::RKnee)] = at(-28, 290);
  j[core::index(core::Joint::LKnee)] = at(28, 290);
  j[core::index(core::Joint::RAnkle)] = at(-30, 385);
  j[core::index(core::Joint::LAnkle)] = at(30, 385);
  f.height_px = (385 + 28) * scale;
  const auto pt = [&](core::Joint jt) { return cv::Point(int(j[core::index(jt)].x()), int(j[core::index(jt)].y())); };
  const cv::Scalar skin(120, 160, 220), shirt(160, 60, 40), trousers(60, 50, 40);
  const auto limb = [&](core::Joint a, core::Joint b, cv::Scalar c, double w) {
    cv::line(f.bgr, pt(a), pt(b), c, std::max(1, int(w * scale)), cv::LINE_AA);
  };
  const std::vector<cv::Point> torso = {pt(core::Joint::RShoulder), pt(core::Joint::LShoulder), pt(core::Joint::LHip),
                                        pt(core::Joint::RHip)};
  cv::fillConvexPoly(f.bgr, torso, shirt, cv::LINE_AA);
  limb(core::Joint::RShoulder, core::Joint::RElbow, shirt, 24);
  limb(core::Joint::LShoulder, core::Joint::LElbow, shirt, 24);
  limb(core::Joint::RElbow, core::Joint::RWrist, skin, 18);
  limb(core::Joint::LElbow, core::Joint::LWrist, skin, 18);
  limb(core::Joint::RHip, core::Joint::RKnee, trousers, 30);
  limb(core::Joint::LHip, core::Joint::LKnee, trousers, 30);
  limb(core::Joint::RKnee, core::Joint::RAnkle, trousers, 26);
  limb(core::Joint::LKnee, core::Joint::LAnkle, trousers, 26);
  cv::line(f.bgr, pt(core::Joint::Neck), cv::Point(int(centre_x), int(120 + 25 * scale)), skin,
           std::max(1, int(16 * scale)));
  cv::ellipse(f.bgr, pt(core::Joint::Head), cv::Size(int(22 * scale), int(28 * scale)), 0, 0, 360, skin, cv::FILLED,
              cv::LINE_AA);
  for (int side : {-1, 1})
    cv::circle(f.bgr, cv::Point(int(centre_x + side * 8 * scale), int(120 - 4 * scale)), std::max(1, int(3 * scale)),
               cv::Scalar(40, 40, 40), cv::FILLED);
  return f;
}

struct Case {
  CnnModel model;
  CnnTiling tiling;
  double scale;
  const char* name;
};

class DrawnFigure : public ::testing::TestWithParam<Case> {};

TEST_P(DrawnFigure, OnePersonWithLimbJointsNearTheDrawingAndLeftRightRight) {
  const Case c = GetParam();
  const std::string file = c.model == CnnModel::PoseNet ? "posenet.onnx" : "movenet-multipose.onnx";
  if (!test::model_cache_has(file)) GTEST_SKIP() << test::missing_model_message(file);
  const Figure fig = draw_figure({960, 540}, c.scale, 300);
  CnnSettings s;
  s.model = c.model;
  s.tiling = c.tiling;
  auto backend = make_cnn_backend(s);
  core::RgbdFrame frame;
  frame.colour_bgr = fig.bgr;
  const auto people = backend->detect(frame);
  ASSERT_EQ(people.size(), 1u);
  const Skeleton2D& p = people[0];
  const double tolerance = 0.1 * fig.height_px;
  double worst = 0.0;
  // Ankles excluded: the drawing has no feet, so where its ankle is is a matter of taste.
  for (core::Joint j : {core::Joint::Head, core::Joint::Neck, core::Joint::RShoulder, core::Joint::RElbow,
                        core::Joint::RWrist, core::Joint::LShoulder, core::Joint::LElbow, core::Joint::LWrist,
                        core::Joint::RHip, core::Joint::RKnee, core::Joint::LHip, core::Joint::LKnee}) {
    ASSERT_GT(p.confidence[core::index(j)], 0.0f) << core::joint_name(j) << " not found";
    const double err = (p.uv_px[core::index(j)] - fig.joints_px[core::index(j)]).norm();
    worst = std::max(worst, err);
    EXPECT_LT(err, tolerance) << core::joint_name(j);
    if (core::mirror(j) != j) {
      EXPECT_LT(err, (p.uv_px[core::index(j)] - fig.joints_px[core::index(core::mirror(j))]).norm())
          << core::joint_name(j) << " is on the wrong side";
    }
  }
  std::printf("[ drawn figure ] %s: score %.2f, worst joint error %.1f px (figure %.0f px tall)\n", c.name, p.score,
              worst, fig.height_px);
}

INSTANTIATE_TEST_SUITE_P(
    Cnn, DrawnFigure,
    ::testing::Values(Case{CnnModel::MoveNetMultiPose, CnnTiling::FullFrame, 1.0, "MoveNetFullFrame"},
                      Case{CnnModel::MoveNetMultiPose, CnnTiling::Tiles2x1, 0.35, "MoveNetSmallTiles2x1"},
                      Case{CnnModel::PoseNet, CnnTiling::FullFrame, 1.0, "PoseNetFullFrame"},
                      Case{CnnModel::PoseNet, CnnTiling::Tiles2x1, 0.35, "PoseNetSmallTiles2x1"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
