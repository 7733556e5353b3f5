// The CNN backends end to end on synthetic frames (the renderer's frames of the default scene come
// later): errors for a missing model and bad frames; an empty scene gives nobody; same frame,
// same output. Tests needing the model skip without the `make models` cache.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "model_fixture.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"
#include "detector/cnn/network_backend.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

TEST(CnnBackend, MissingModelFileIsAnInputErrorNamingIt) {
  CnnSettings s;
  s.model_path = "/nonexistent/movenet.onnx";
  try {
    MoveNetBackend backend(s);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/movenet.onnx");
    EXPECT_NE(std::string(e.what()).find("make models"), std::string::npos);
  }
  s.model = CnnModel::PoseNet;
  EXPECT_THROW(make_cnn_backend(s), core::InputError);
}

TEST(CnnBackend, DefaultModelPathFollowsMvskelModelsDir) {
  const char* old = std::getenv("MVSKEL_MODELS_DIR");
  const std::string saved = old ? old : "";
  setenv("MVSKEL_MODELS_DIR", "/tmp/mvskel-models-test", 1);
  EXPECT_EQ(default_model_path(CnnModel::PoseNet), "/tmp/mvskel-models-test/posenet.onnx");
  EXPECT_EQ(default_model_path(CnnModel::MoveNetMultiPose), "/tmp/mvskel-models-test/movenet-multipose.onnx");
  if (old) setenv("MVSKEL_MODELS_DIR", saved.c_str(), 1); else unsetenv("MVSKEL_MODELS_DIR");
}

core::RgbdFrame frame_of(const cv::Mat& colour) {
  core::RgbdFrame f;
  f.camera_name = "test";
  f.colour_bgr = colour;
  return f;
}

class CnnBackendWithModel : public ::testing::TestWithParam<CnnModel> {
 protected:
  void SetUp() override {
    const std::string file = GetParam() == CnnModel::PoseNet ? "posenet.onnx" : "movenet-multipose.onnx";
    if (!test::model_cache_has(file)) GTEST_SKIP() << test::missing_model_message(file);
  }
};

TEST_P(CnnBackendWithModel, BadFramesAreInputErrors) {
  CnnSettings s;
  s.model = GetParam();
  auto backend = make_cnn_backend(s);
  EXPECT_THROW(backend->detect(frame_of(cv::Mat())), core::InputError);
  EXPECT_THROW(backend->detect(frame_of(cv::Mat(540, 960, CV_8UC1, cv::Scalar(0)))), core::InputError);
}

TEST_P(CnnBackendWithModel, AnEmptyRoomHasNobodyAndTheOutputIsRepeatable) {
  cv::Mat room(540, 960, CV_8UC3);
  for (int y = 0; y < room.rows; ++y)  // a wall and a floor
    room.row(y).setTo(y < 300 ? cv::Scalar(180, 190, 200) : cv::Scalar(90, 110, 130));
  for (CnnTiling tiling : {CnnTiling::FullFrame, CnnTiling::Tiles2x1, CnnTiling::PersonCrops}) {
    CnnSettings s;
    s.model = GetParam();
    s.tiling = tiling;
    auto backend = make_cnn_backend(s);
    const auto a = backend->detect(frame_of(room));
    EXPECT_TRUE(a.empty()) << a.size() << " people in an empty room (score " << (a.empty() ? 0 : a[0].score) << ")";
    const auto b = backend->detect(frame_of(room));
    ASSERT_EQ(a.size(), b.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CnnBackendWithModel, ::testing::Values(CnnModel::MoveNetMultiPose, CnnModel::PoseNet),
                         [](const auto& info) { return info.param == CnnModel::PoseNet ? "PoseNet" : "MoveNet"; });

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
