// PoseNetBackend: letterbox -> OpenCV DNN -> decode_posenet -> image pixels -> 15-joint model.
#include "detector/cnn/network_backend.hpp"

#include <opencv2/core/utility.hpp>

#include "detector/cnn/letterbox.hpp"
#include "detector/cnn/onnx_net.hpp"
#include "detector/cnn/posenet_decode.hpp"
#include "detector/cnn/regions.hpp"

namespace mvskel::tracker::detector::cnn {

// MobileNetV1 PoseNet as exported by posenet-python: 385x385 RGB in [-1, 1] (pixel/127.5 - 1),
// output stride 16 (385 = 24 * 16 + 1: cell i sits on input pixel 16 i).
static constexpr int kPoseNetInput = 385;

template <>
struct NetworkBackend<CnnModel::PoseNet>::Impl {
  static constexpr int kKeypoints = kCocoKeypoints;
  CnnSettings settings;
  OnnxNet net;
  PoseNetDecodeParams params;

  explicit Impl(CnnSettings s)
      : settings(std::move(s)),
        net(settings.model_path.empty() ? default_model_path(CnnModel::PoseNet) : settings.model_path,
            {"heatmap", "offset", "displacement_fwd", "displacement_bwd"}) {
    params.max_people = settings.max_people;
    params.local_max_radius = settings.posenet_local_max_radius;
    params.nms_radius_px = settings.posenet_nms_radius_px;
  }

  std::vector<Person17> run(const cv::Mat& bgr, const cv::Rect& region) {
    InputWindow window;
    const cv::Mat input = letterbox(bgr, region, {kPoseNetInput, kPoseNetInput}, &window);
    const std::vector<cv::Mat>& out = net.forward(rgb_blob(input, 127.5, 1.0 / 127.5));
    PoseNetHeads heads;
    heads.grid_h = out[0].size[2];
    heads.grid_w = out[0].size[3];
    heads.output_stride = (kPoseNetInput - 1) / (heads.grid_w - 1);
    heads.heatmap = out[0].ptr<float>();
    heads.offset = out[1].ptr<float>();
    heads.displacement_fwd = out[2].ptr<float>();
    heads.displacement_bwd = out[3].ptr<float>();
    std::vector<Person17> people;
    for (Person17 p : decode_posenet(heads, params)) {
      if (p.score < settings.person_threshold) continue;
      for (int k = 0; k < kCocoKeypoints; ++k) {
        // Pixel-index input coordinates -> continuous (+0.5) -> image pixels.
        p.uv_px[k] = to_image_px(window, p.uv_px[k] + Eigen::Vector2d::Constant(0.5));
        if (p.confidence[k] <= settings.keypoint_threshold) p.confidence[k] = 0.0f;
      }
      people.push_back(p);
    }
    return people;
  }
};

template class NetworkBackend<CnnModel::PoseNet>;

}  // namespace mvskel::tracker::detector::cnn
