#include "detector/cnn/caffe_net.hpp"

#include <filesystem>

#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

// OpenPose's models are not redistributable with mvskel (OpenPose's academic licence) and no
// package reachable here ships them: the user points the settings at their own copies.
constexpr const char* kWhere =
    "OpenPose's model files are not shipped with mvskel; OpenPose's models/getModels.sh downloads them "
    "(models/pose/body_25/pose_deploy.prototxt + pose_iter_584000.caffemodel, or "
    "models/pose/coco/pose_deploy_linevec.prototxt + pose_iter_440000.caffemodel)";

void check_file(const std::string& path, const std::string& field) {
  if (path.empty()) throw core::InputError(field + ": required for the OpenPose backend; " + kWhere);
  if (!std::filesystem::is_regular_file(path))
    throw core::InputError(core::SourceMark{path, 0, 0}, "file not found (" + field + "); " + kWhere);
}

}  // namespace

CaffeNet::CaffeNet(const CaffeFiles& f) : prototxt_(f.prototxt) {
  check_file(f.prototxt, f.prototxt_field);
  check_file(f.caffemodel, f.caffemodel_field);
  try {
    net_ = cv::dnn::readNetFromCaffe(f.prototxt, f.caffemodel);
  } catch (const cv::Exception& e) {
    throw core::InputError(core::SourceMark{f.prototxt, 0, 0},
                           "OpenCV DNN cannot import the Caffe model (with " + f.caffemodel + "): " + e.what());
  }
  if (net_.empty()) throw core::InputError(core::SourceMark{f.prototxt, 0, 0}, "OpenCV DNN imported an empty network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

const cv::Mat& CaffeNet::forward(const cv::Mat& blob) {
  net_.setInput(blob);
  output_ = net_.forward();
  return output_;
}

}  // namespace mvskel::tracker::detector::cnn
