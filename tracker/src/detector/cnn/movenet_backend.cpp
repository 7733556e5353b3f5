// MoveNetBackend: letterbox -> OpenCV DNN (the ONNX cut at MoveNet's heads) -> decode_movenet ->
// image pixels -> the 15-joint model.
#include "detector/cnn/network_backend.hpp"

#include <opencv2/core/utility.hpp>

#include "detector/cnn/letterbox.hpp"
#include "detector/cnn/movenet_decode.hpp"
#include "detector/cnn/onnx_net.hpp"
#include "detector/cnn/regions.hpp"

namespace mvskel::tracker::detector::cnn {

// The model's input: 256x256 RGB, values 0..255 (its graph maps them to [-1, 1] itself).
static constexpr int kMoveNetInput = 256;

template <>
struct NetworkBackend<CnnModel::MoveNetMultiPose>::Impl {
  static constexpr int kKeypoints = kCocoKeypoints;
  CnnSettings settings;
  OnnxNet net;
  MoveNetDecodeParams params;

  explicit Impl(CnnSettings s)
      : settings(std::move(s)),
        net(settings.model_path.empty() ? default_model_path(CnnModel::MoveNetMultiPose) : settings.model_path,
            {"center", "keypoint_heatmap", "keypoint_regression", "keypoint_offset", "box_offset", "box_scale"}) {
    params.max_people = settings.max_people;
    params.keypoint_threshold = settings.keypoint_threshold;
  }

  std::vector<Person17> run(const cv::Mat& bgr, const cv::Rect& region) {
    InputWindow window;
    const cv::Mat input = letterbox(bgr, region, {kMoveNetInput, kMoveNetInput}, &window);
    const std::vector<cv::Mat>& out = net.forward(rgb_blob(input, 0.0, 1.0));
    MoveNetHeads heads;
    heads.grid_h = out[0].size[2];
    heads.grid_w = out[0].size[3];
    heads.center = out[0].ptr<float>();
    heads.heatmap = out[1].ptr<float>();
    heads.regression = out[2].ptr<float>();
    heads.offset = out[3].ptr<float>();
    heads.box_offset = out[4].ptr<float>();
    heads.box_scale = out[5].ptr<float>();
    std::vector<Person17> people;
    for (const MoveNetPerson& m : decode_movenet(heads, params)) {
      if (m.score < settings.person_threshold) continue;
      Person17 p;
      p.score = m.score;
      for (int k = 0; k < kCocoKeypoints; ++k) {
        // Normalised [0, 1] of the input, as continuous coordinates (see docs/cnn-backend.md).
        p.uv_px[k] = to_image_px(window, {double(m.x[k]) * kMoveNetInput, double(m.y[k]) * kMoveNetInput});
        p.confidence[k] = m.keypoint_score[k] > settings.keypoint_threshold ? m.keypoint_score[k] : 0.0f;
      }
      people.push_back(p);
    }
    return people;
  }
};

template class NetworkBackend<CnnModel::MoveNetMultiPose>;

}  // namespace mvskel::tracker::detector::cnn
