// OpenPoseBackend end to end without OpenPose's weights: a weight-free Caffe network (average
// pooling by the stride, slices, shifts and a concat) that turns a drawn frame into an output blob
// of BODY_25's exact layout. The frame's magenta disc becomes the neck heatmap (red plane), its
// cyan disc the MidHip heatmap (green plane) and the blue band between them the neck->MidHip PAF
// (y channel of limb 0): the person found must have NECK and CHEST (= MidHip) at the discs, in
// image pixels. This pins readNetFromCaffe loading, OpenPose's input (BGR, value / 256 - 0.5),
// the channel indexing, the coordinates back through the letterbox and the joint mapping.
// The real models' test needs the user's files and is not run here (mvskel does not ship them).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "detector/cnn/openpose_layout.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"
#include "detector/cnn/network_backend.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {
namespace fs = std::filesystem;

class OpenPoseBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mvskel_openpose_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    write_prototxt(dir_ / "layout.prototxt");
    std::ofstream(dir_ / "empty.caffemodel").flush();  // no layer has weights: an empty NetParameter
  }
  void TearDown() override { fs::remove_all(dir_); }

  // BODY_25's 78 channels built from the image's planes: "hr" (red), "hg" (green), "hb" (blue)
  // in [0, 1] (the input's value / 256 - 0.5, + 0.5) and "zero".
  static void write_prototxt(const fs::path& path) {
    const cnn::OpenPoseLayout& L = cnn::openpose_layout(OpenPoseModel::Body25);
    std::ofstream f(path);
    f << "name: \"body25_layout\"\ninput: \"image\"\ninput_dim: 1\ninput_dim: 3\ninput_dim: 368\ninput_dim: 656\n"
      << "layer { name: \"pool\" type: \"Pooling\" bottom: \"image\" top: \"pool\" "
         "pooling_param { pool: AVE kernel_size: 8 stride: 8 } }\n"
      << "layer { name: \"split\" type: \"Slice\" bottom: \"pool\" top: \"b\" top: \"g\" top: \"r\" "
         "slice_param { axis: 1 slice_point: 1 slice_point: 2 } }\n";
    for (const char* c : {"b", "g", "r"})
      f << "layer { name: \"h" << c << "\" type: \"Power\" bottom: \"" << c << "\" top: \"h" << c
        << "\" power_param { shift: 0.5 } }\n";
    f << "layer { name: \"zero\" type: \"Power\" bottom: \"b\" top: \"zero\" power_param { scale: 0 } }\n";
    f << "layer { name: \"net_output\" type: \"Concat\"";
    for (int c = 0; c < L.channels(); ++c) {
      const char* plane = "zero";
      if (c == 1) plane = "hr";                                           // Neck heatmap
      if (c == 8) plane = "hg";                                           // MidHip heatmap
      if (c == L.first_paf_channel() + L.paf_x_y[0].second) plane = "hb";  // limb 0 (neck->MidHip), y
      f << " bottom: \"" << plane << "\"";
    }
    f << " top: \"net_output\" concat_param { axis: 1 } }\n";
  }

  CnnSettings settings() const {
    CnnSettings s;
    s.model = CnnModel::OpenPose;
    s.openpose.prototxt_path = (dir_ / "layout.prototxt").string();
    s.openpose.caffemodel_path = (dir_ / "empty.caffemodel").string();
    s.openpose.min_parts = 2;  // the drawn person has two parts
    return s;
  }

  static core::RgbdFrame frame_with_torso(const cv::Point& neck, const cv::Point& mid_hip) {
    core::RgbdFrame f;
    f.camera_name = "test";
    f.colour_bgr = cv::Mat(1080, 1920, CV_8UC3, cv::Scalar::all(0));
    cv::rectangle(f.colour_bgr, cv::Rect(neck.x - 24, neck.y - 40, 48, mid_hip.y - neck.y + 80), cv::Scalar(255, 0, 0),
                  cv::FILLED);
    cv::circle(f.colour_bgr, neck, 24, cv::Scalar(255, 0, 255), cv::FILLED, cv::LINE_AA);
    cv::circle(f.colour_bgr, mid_hip, 24, cv::Scalar(255, 255, 0), cv::FILLED, cv::LINE_AA);
    return f;
  }

  fs::path dir_;
};

TEST_F(OpenPoseBackendTest, DrawnTorsoThroughACaffeNetworkOfBody25Layout) {
  OpenPoseBackend backend(settings());
  const cv::Point neck(900, 380), mid_hip(930, 720);
  const std::vector<Skeleton2D> people = backend.detect(frame_with_torso(neck, mid_hip));
  ASSERT_EQ(people.size(), 1u);
  const Skeleton2D& p = people[0];
  // One output cell (8 input px) is 1080 / 368 * 8 = 23.5 image px; half of it is the bound.
  const double tolerance_px = 0.5 * 8.0 * 1080.0 / 368.0;
  ASSERT_GT(p.confidence[core::index(core::Joint::Neck)], 0.5f);
  ASSERT_GT(p.confidence[core::index(core::Joint::Chest)], 0.5f);
  const double neck_err = (p.uv_px[core::index(core::Joint::Neck)] - Eigen::Vector2d(neck.x, neck.y)).norm();
  const double chest_err = (p.uv_px[core::index(core::Joint::Chest)] - Eigen::Vector2d(mid_hip.x, mid_hip.y)).norm();
  std::printf("[ openpose ] drawn torso: neck error %.1f px, MidHip (CHEST) error %.1f px, score %.2f\n", neck_err,
              chest_err, p.score);
  EXPECT_LT(neck_err, tolerance_px);
  EXPECT_LT(chest_err, tolerance_px);
  for (int j = 0; j < core::kNumJoints; ++j) {
    if (j != core::index(core::Joint::Neck) && j != core::index(core::Joint::Chest)) {
      EXPECT_EQ(p.confidence[j], 0.0f) << j;
    }
  }
  EXPECT_GT(p.score, 0.5f);
}

TEST_F(OpenPoseBackendTest, TheDefaultTwoPartMinimumOfThreeDropsTheTorso) {
  CnnSettings s = settings();
  s.openpose.min_parts = 3;
  OpenPoseBackend backend(s);
  EXPECT_TRUE(backend.detect(frame_with_torso({900, 380}, {930, 720})).empty());
}

TEST_F(OpenPoseBackendTest, ModelKindNotMatchingTheNetworkIsAnError) {
  CnnSettings s = settings();
  s.openpose.model = OpenPoseModel::Coco18;
  auto backend = make_cnn_backend(s);
  try {
    backend->detect(frame_with_torso({900, 380}, {930, 720}));
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outputs 78 channels, but coco has 57"), std::string::npos) << e.what();
  }
}

TEST_F(OpenPoseBackendTest, MissingOrUnsetModelFilesNameTheFieldAndTheFile) {
  CnnSettings s = settings();
  s.openpose.caffemodel_path = (dir_ / "nope.caffemodel").string();
  try {
    OpenPoseBackend backend(s);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, (dir_ / "nope.caffemodel").string());
    EXPECT_NE(std::string(e.what()).find("detector.cnn.openpose.caffemodel"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("getModels.sh"), std::string::npos) << e.what();
  }
  s = settings();
  s.openpose.prototxt_path.clear();
  try {
    OpenPoseBackend backend(s);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.cnn.openpose.prototxt: required"), std::string::npos) << e.what();
  }
}

TEST_F(OpenPoseBackendTest, BadFramesAreInputErrors) {
  OpenPoseBackend backend(settings());
  core::RgbdFrame f;
  EXPECT_THROW(backend.detect(f), core::InputError);
  f.colour_bgr = cv::Mat(540, 960, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(backend.detect(f), core::InputError);
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
