#pragma once
// Byte-wise image comparison for the simulator's tests: the simulator promises byte-identical
// output (same scene and seed, any thread count, any renderer), so its tests compare bytes.
#include <cstring>

#include <opencv2/core/mat.hpp>

namespace mvskel::sim::test {

// Same size, type and bytes (NaNs compare by their bits).
inline bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  const std::size_t row_bytes = a.cols * a.elemSize();
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), row_bytes) != 0) return false;
  return true;
}

}  // namespace mvskel::sim::test
