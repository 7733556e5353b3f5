#pragma once
// An ONNX model run by OpenCV DNN: loading with clear errors, and one forward pass.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/dnn.hpp>

namespace mvskel::tracker::detector::cnn {

class OnnxNet {
 public:
  // Throws InputError naming the file (and `make models`) when it is missing or does not import.
  OnnxNet(const std::string& path, std::vector<std::string> output_names);
  // blob: NCHW float32. Returns the outputs in the order of output_names (NCHW float32).
  const std::vector<cv::Mat>& forward(const cv::Mat& blob);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> output_names_;
  cv::dnn::Net net_;
  std::vector<cv::Mat> outputs_;
};

// The network input for an RGB-trained model from a BGR image: NCHW float32, R G B planes,
// value = (pixel - mean) * scale.
cv::Mat rgb_blob(const cv::Mat& bgr_input, double mean, double scale);

}  // namespace mvskel::tracker::detector::cnn
