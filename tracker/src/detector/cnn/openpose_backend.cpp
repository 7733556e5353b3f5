// OpenPoseBackend: letterbox -> OpenCV DNN (OpenPose's Caffe model) -> decode_openpose -> image
// pixels -> the 15-joint model.
#include "detector/cnn/network_backend.hpp"

#include <algorithm>

#include <opencv2/core/utility.hpp>
#include <opencv2/dnn.hpp>

#include "detector/cnn/caffe_net.hpp"
#include "detector/cnn/letterbox.hpp"
#include "detector/cnn/openpose_decode.hpp"
#include "detector/cnn/regions.hpp"
#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector::cnn {

template <>
struct NetworkBackend<CnnModel::OpenPose>::Impl {
  static constexpr int kKeypoints = core::kNumJoints;
  CnnSettings settings;
  CaffeNet net;

  explicit Impl(CnnSettings s)
      : settings(std::move(s)),
        net(CaffeFiles{settings.openpose.prototxt_path, "detector.cnn.openpose.prototxt",
                       settings.openpose.caffemodel_path, "detector.cnn.openpose.caffemodel"}) {}

  std::vector<Person15> run(const cv::Mat& bgr, const cv::Rect& region) {
    const OpenPoseSettings& op = settings.openpose;
    InputWindow window;
    const cv::Mat input = letterbox(bgr, region, {op.input_width, op.input_height}, &window);
    // OpenPose's input: BGR as OpenCV reads it, value / 256 - 0.5 (uCharCvMatToFloatPtr in
    // OpenPose's utilities/openCv.cpp); the black bars are 0 there too.
    const cv::Mat blob = cv::dnn::blobFromImage(input, 1.0 / 256.0, cv::Size(), cv::Scalar::all(128.0),
                                                /*swapRB=*/false, /*crop=*/false, CV_32F);
    const cv::Mat& out = net.forward(blob);
    if (out.dims != 4 || out.size[0] != 1)
      throw core::InputError(core::SourceMark{net.prototxt(), 0, 0}, "the network's output is not one NCHW blob");
    const OpenPoseOutput view{out.size[1], out.size[2], out.size[3], out.ptr<float>()};
    std::vector<Person15> people;
    for (const OpenPosePerson& o : decode_openpose(view, op.model, op)) {
      Person15 p;
      p.score = std::min(1.0f, o.score());
      if (p.score < settings.person_threshold) continue;
      for (int part = 0; part < int(o.uv_in.size()); ++part) {
        const auto joint = openpose_to_paper(op.model, part);
        if (!joint || o.part_score[part] <= settings.keypoint_threshold) continue;
        p.uv_px[core::index(*joint)] = to_image_px(window, o.uv_in[part]);
        p.confidence[core::index(*joint)] = o.part_score[part];
      }
      if (op.model == OpenPoseModel::Coco18) add_chest(p);
      people.push_back(p);
      if (int(people.size()) == settings.max_people) break;  // sorted by score: the best ones
    }
    return people;
  }

  // COCO-18 has no chest: CHEST from the hips and shoulders (chest_2d), as for COCO-17.
  static void add_chest(Person15& p) {
    core::JointArray<bool> valid{};
    for (int j = 0; j < core::kNumJoints; ++j) valid[j] = p.confidence[j] > 0.0f;
    const auto chest = core::chest_2d(p.uv_px, valid);
    if (!chest) return;
    float c = 1.0f;
    for (core::Joint j : {core::Joint::LHip, core::Joint::RHip, core::Joint::LShoulder, core::Joint::RShoulder})
      c = std::min(c, p.confidence[core::index(j)]);
    p.uv_px[core::index(core::Joint::Chest)] = *chest;
    p.confidence[core::index(core::Joint::Chest)] = c;
  }
};

template class NetworkBackend<CnnModel::OpenPose>;

}  // namespace mvskel::tracker::detector::cnn
