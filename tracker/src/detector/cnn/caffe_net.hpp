#pragma once
// A Caffe model (prototxt + caffemodel) run by OpenCV DNN: loading with errors that name the
// settings field and the file, and one forward pass of the network's final output.
#include <string>

#include <opencv2/core/mat.hpp>
#include <opencv2/dnn.hpp>

namespace mvskel::tracker::detector::cnn {

struct CaffeFiles {
  std::string prototxt, prototxt_field;      // path; the settings field it came from (for errors)
  std::string caffemodel, caffemodel_field;  // same
};

class CaffeNet {
 public:
  // Throws InputError when a path is empty or missing (naming its field) or the model does not import.
  explicit CaffeNet(const CaffeFiles& files);
  // blob: NCHW float32. Returns the network's last output (NCHW float32).
  const cv::Mat& forward(const cv::Mat& blob);
  const std::string& prototxt() const { return prototxt_; }

 private:
  std::string prototxt_;
  cv::dnn::Net net_;
  cv::Mat output_;
};

}  // namespace mvskel::tracker::detector::cnn
