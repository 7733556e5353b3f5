// The converted ONNX models, run by OpenCV DNN, agree with the NumPy reference executor of the
// original tfjs graphs (tools/models/tfjs_reference.py) on the fixed fixture input; and the C++
// MoveNet decoder reproduces the graph's own in-graph decoding (its 1x6x56 output) from the same
// heads. Needs the `make models` cache; skips with a message otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "detector/cnn/movenet_decode.hpp"
#include "detector/cnn/onnx_net.hpp"
#include "model_fixture.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

using test::ModelFixture;

// Largest |a - b| relative to max(1, max |b|): the heads' values range up to ~165 (PoseNet's
// displacements), so an absolute bound alone would be meaningless for some and loose for others.
double relative_max_error(const cv::Mat& a, const cv::Mat& b) {
  const cv::Mat fa = a.reshape(1, 1), fb = b.reshape(1, 1);
  return cv::norm(fa, fb, cv::NORM_INF) / std::max(1.0, cv::norm(fb, cv::NORM_INF));
}

void check_agreement(const std::string& spec, const std::vector<std::string>& outputs) {
  if (!test::model_cache_has(spec + ".onnx") || !test::model_cache_has(spec + ".fixture.bin"))
    GTEST_SKIP() << test::missing_model_message(spec + ".onnx");
  const ModelFixture fixture(spec);
  cnn::OnnxNet net(test::model_cache_file(spec + ".onnx"), outputs);
  const std::vector<cv::Mat>& out = net.forward(fixture.tensor("input"));
  ASSERT_EQ(out.size(), outputs.size());
  for (size_t i = 0; i < outputs.size(); ++i) {
    const cv::Mat ref = fixture.tensor(outputs[i]);
    ASSERT_EQ(out[i].total(), ref.total()) << outputs[i];
    const double err = relative_max_error(out[i], ref);
    std::printf("[ agreement ] %s %-20s max |onnx - reference| / max(1, max|reference|) = %.2e\n",
                spec.c_str(), outputs[i].c_str(), err);
    EXPECT_LT(err, 1e-4) << spec << " output " << outputs[i];
  }
}

TEST(CnnModelAgreement, MoveNetOnnxMatchesTfjsReference) {
  check_agreement("movenet-multipose", {"center", "keypoint_heatmap", "keypoint_regression",
                                        "keypoint_offset", "box_offset", "box_scale"});
}

TEST(CnnModelAgreement, PoseNetOnnxMatchesTfjsReference) {
  check_agreement("posenet", {"heatmap", "offset", "displacement_fwd", "displacement_bwd"});
}

// Decodes the fixture's heads `prefix`* with the C++ decoder; returns the largest difference to
// the graph's own decoded output (1 x 6 x 56: 17 x (y, x, score), box, person score).
double decoder_vs_graph(const ModelFixture& fixture, const std::string& prefix) {
  const cv::Mat centre = fixture.tensor(prefix + "center"), heat = fixture.tensor(prefix + "keypoint_heatmap"),
                reg = fixture.tensor(prefix + "keypoint_regression"), off = fixture.tensor(prefix + "keypoint_offset"),
                box_off = fixture.tensor(prefix + "box_offset"), box_scale = fixture.tensor(prefix + "box_scale");
  const cv::Mat final_out = fixture.tensor(prefix + "reference_final");
  cnn::MoveNetHeads heads;
  heads.grid_h = centre.size[2];
  heads.grid_w = centre.size[3];
  heads.center = centre.ptr<float>();
  heads.heatmap = heat.ptr<float>();
  heads.regression = reg.ptr<float>();
  heads.offset = off.ptr<float>();
  heads.box_offset = box_off.ptr<float>();
  heads.box_scale = box_scale.ptr<float>();
  const std::vector<cnn::MoveNetPerson> people = cnn::decode_movenet(heads, cnn::MoveNetDecodeParams{});
  EXPECT_EQ(people.size(), 6u);
  EXPECT_EQ(final_out.total(), 6u * 56u);
  if (people.size() != 6u || final_out.total() != 6u * 56u) return INFINITY;
  const float* g = final_out.ptr<float>();
  double max_err = 0.0;
  int scored_people = 0;
  for (int i = 0; i < 6; ++i) {
    const float* row = g + i * 56;
    for (int k = 0; k < 17; ++k) {
      max_err = std::max({max_err, std::fabs(double(people[i].y[k]) - row[3 * k]),
                          std::fabs(double(people[i].x[k]) - row[3 * k + 1]),
                          std::fabs(double(people[i].keypoint_score[k]) - row[3 * k + 2])});
    }
    for (int b = 0; b < 4; ++b) max_err = std::max(max_err, std::fabs(double(people[i].box[b]) - row[51 + b]));
    max_err = std::max(max_err, std::fabs(double(people[i].score) - row[55]));
    scored_people += row[55] > 0.0f ? 1 : 0;
  }
  std::printf("[ agreement ] movenet decoder vs graph decoding (%s heads, %d people with a score > 0): "
              "max |difference| = %.2e\n", prefix.empty() ? "model" : "boosted", scored_people, max_err);
  return max_err;
}

TEST(CnnModelAgreement, MoveNetDecoderReproducesTheGraphsOwnDecoding) {
  if (!test::model_cache_has("movenet-multipose.fixture.bin"))
    GTEST_SKIP() << test::missing_model_message("movenet-multipose.fixture.bin");
  const ModelFixture fixture("movenet-multipose");
  // The model's heads on the fixed input (nobody in it: all person scores 0), and the same heads
  // with boosted heatmaps (make_fixture.py decode_case), where the person-score path counts.
  EXPECT_LT(decoder_vs_graph(fixture, ""), 1e-5);
  EXPECT_LT(decoder_vs_graph(fixture, "boosted_"), 1e-5);
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
