#pragma once
// The checks the readers of OpenCV FileStorage files (iai_kinect2 calibration, rig files) make
// before they let OpenCV look inside: that the document is a mapping (OpenCV's operator[] on any
// other document fails an assertion, a cv::Exception), and a matrix's shape (OpenCV allocates
// rows x cols elements as the file says before it reads `data`, so `cols: 2000000000` would
// take gigabytes, or end the process, before the element count is found wrong).
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace mvskel::core::io {

// The calibration matrices are at most 4x4, distortion vectors at most 1x14 (OpenCV's longest
// model): a side beyond this is not a calibration.
inline constexpr int kMaxFileStorageMatrixSide = 16;

// What is wrong with `node` as an !!opencv-matrix header (rows and cols integers in
// [1, kMaxFileStorageMatrixSide]), or nothing; the element type and data are left to OpenCV.
inline std::optional<std::string> matrix_header_problem(const cv::FileNode& node) {
  if (!node.isMap()) return "not an OpenCV matrix (!!opencv-matrix with rows, cols, dt, data)";
  for (const char* side : {"rows", "cols"}) {
    const cv::FileNode n = node[side];
    if (!n.isInt()) return std::string("not an OpenCV matrix ('") + side + "' must be an integer)";
    const int v = static_cast<int>(n);
    if (v < 1 || v > kMaxFileStorageMatrixSide)
      return std::string("'") + side + "' is " + std::to_string(v) + ", not in [1, " +
             std::to_string(kMaxFileStorageMatrixSide) + "] (calibration matrices are small)";
  }
  return std::nullopt;
}

// fs[key], or nothing when a document of the file is not a mapping: FileStorage::operator[] looks
// the key up in every document and fails an assertion on one that is not (a cv::Exception).
inline std::optional<cv::FileNode> top_level_field(const cv::FileStorage& fs, const std::string& key) {
  try {
    return fs[key];
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
}

}  // namespace mvskel::core::io
