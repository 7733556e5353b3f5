#pragma once
// PNG encoding through libpng itself, with every setting that decides the bytes (zlib level and
// strategy, row filter) fixed by the caller, for core::io::write_png (atomic_file.hpp). OpenCV's
// encoder leaves libpng's adaptive row filter on (libpng tries all five filters on every row and
// keeps the one with the smallest sum of absolute values), which is most of its CPU on the
// recorder's images; the filter is the caller's choice here.
#include <string>

#include <opencv2/core/mat.hpp>

#include "mvskel/core/io/atomic_file.hpp"

namespace mvskel::core::io::detail {

// image: non-empty, CV_8U or CV_16U with 1, 3 (BGR, stored as RGB) or 4 (BGRA, stored as RGBA)
// channels; zlib_level 0-9. Returns the complete PNG file. Throws std::invalid_argument for any
// other image or level, std::runtime_error when libpng fails (out of memory).
std::string encode_png(const cv::Mat& image, int zlib_level, PngStrategy strategy, PngFilter filter);

}  // namespace mvskel::core::io::detail
