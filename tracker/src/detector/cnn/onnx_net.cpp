#include "detector/cnn/onnx_net.hpp"

#include <filesystem>

#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector::cnn {

OnnxNet::OnnxNet(const std::string& path, std::vector<std::string> output_names)
    : path_(path), output_names_(std::move(output_names)) {
  if (!std::filesystem::is_regular_file(path))
    throw core::InputError(core::SourceMark{path, 0, 0},
                           "CNN model not found; run `make models` (or set MVSKEL_MODELS_DIR)");
  try {
    net_ = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception& e) {
    throw core::InputError(core::SourceMark{path, 0, 0},
                           std::string("OpenCV DNN cannot import the model: ") + e.what());
  }
  if (net_.empty()) throw core::InputError(core::SourceMark{path, 0, 0}, "OpenCV DNN imported an empty network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  for (const std::string& name : output_names_)
    if (net_.getLayerId(name) < 0)
      throw core::InputError(core::SourceMark{path, 0, 0},
                             "the model has no output '" + name + "' (not made by `make models`?)");
}

const std::vector<cv::Mat>& OnnxNet::forward(const cv::Mat& blob) {
  net_.setInput(blob);
  net_.forward(outputs_, output_names_);
  return outputs_;
}

cv::Mat rgb_blob(const cv::Mat& bgr_input, double mean, double scale) {
  return cv::dnn::blobFromImage(bgr_input, scale, cv::Size(), cv::Scalar::all(mean), /*swapRB=*/true,
                                /*crop=*/false, CV_32F);
}

}  // namespace mvskel::tracker::detector::cnn
