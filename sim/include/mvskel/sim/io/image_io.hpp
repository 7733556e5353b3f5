#pragma once
// Depth and label image files, in the Kinect conventions: float32 metres in OpenEXR (one channel
// "Z"), 16-bit PNG millimetres (0 = no return), 16-bit PNG instance ids, 8-bit PNG part labels.
// Writers are atomic (temp file + rename); readers throw InputError naming the file.
#include <filesystem>

#include <opencv2/core/mat.hpp>

namespace mvskel::sim::io {

void write_depth_exr(const std::filesystem::path& path, const cv::Mat& depth_m);   // CV_32FC1
cv::Mat read_depth_exr(const std::filesystem::path& path);                         // CV_32FC1

// Metres -> millimetres rounded, clamped to 65535; 0, NaN and negative stay 0 (no return).
cv::Mat depth_to_mm16(const cv::Mat& depth_m);
cv::Mat mm16_to_depth(const cv::Mat& depth_mm);
cv::Mat read_image(const std::filesystem::path& path, int cv_imread_flags);

}  // namespace mvskel::sim::io
