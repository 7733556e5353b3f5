#pragma once
// Depth and label image files, in the Kinect conventions: float32 metres in OpenEXR (one channel
// "Y", which cv::imread(f, cv::IMREAD_UNCHANGED) reads as CV_32FC1), 16-bit PNG millimetres
// (0 = no return), 16-bit PNG instance ids, 8-bit PNG part labels. Writers are atomic (temp file
// + rename); readers throw InputError naming the file. docs/formats.md: reading them elsewhere.
#include <filesystem>

#include <opencv2/core/mat.hpp>

namespace mvskel::sim::io {

inline constexpr const char* kDepthExrChannel = "Y";

// The OpenEXR compression of a depth file's blocks; all lossless for FLOAT channels, so they
// change size and time, never a value (figures: bench_recorder's BM_Encode, docs/renderer.md).
//  None  the raw floats.
//  Rle   run-length coding of the byte-interleaved samples: the empty (0) background.
//  Zip   zlib over 16-row blocks after a byte-difference predictor, at `zip_level`.
enum class ExrCompression { None, Rle, Zip };

// depth_m: non-empty CV_32FC1 and zip_level in 0-9 (zlib's levels, used by Zip only; default
// OpenEXR 3.1's own); else std::invalid_argument.
// Throws std::runtime_error (OpenEXR's Iex errors derive from it) when the file cannot be written.
void write_depth_exr(const std::filesystem::path& path, const cv::Mat& depth_m, int zip_level = 4,
                     ExrCompression compression = ExrCompression::Zip);
// CV_32FC1 metres from channel Y; InputError for a missing file, no such channel or a file
// OpenEXR cannot read.
cv::Mat read_depth_exr(const std::filesystem::path& path);

// Metres -> millimetres rounded, clamped to 65535; 0, NaN and negative stay 0 (no return).
cv::Mat depth_to_mm16(const cv::Mat& depth_m);
cv::Mat mm16_to_depth(const cv::Mat& depth_mm);
cv::Mat read_image(const std::filesystem::path& path, int cv_imread_flags);

}  // namespace mvskel::sim::io
