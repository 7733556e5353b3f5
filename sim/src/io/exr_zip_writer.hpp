#pragma once
// A one-channel FLOAT scanline EXR with ZIP compression, its blocks deflated by libdeflate rather
// than by OpenEXR 3.1's own zlib call: the same standard ZIP blocks (OpenEXR file layout, "ZIP
// compression": 16 scanlines, bytes split into two halves, a byte-difference predictor, then a
// zlib stream), which every OpenEXR reader decodes, at 0.55-0.75 of the CPU of zlib at level 1 on
// the recorder's depth images (bench_recorder's BM_Encode, docs/renderer.md "Writing files").
// OpenEXR's core C API (openexr.h) writes the header, the offset table and the chunks.
#include <filesystem>

#include <opencv2/core/mat.hpp>

namespace mvskel::sim::io::detail {

// depth_m: continuous, non-empty CV_32FC1; level: libdeflate's 0-12 (0 stores each block). Writes
// `channel` as the image's only channel. Throws std::runtime_error when OpenEXR cannot write the
// file (the message names it), std::bad_alloc when libdeflate cannot allocate its compressor.
void write_zip_exr(const std::filesystem::path& path, const cv::Mat& depth_m, const char* channel, int level);

}  // namespace mvskel::sim::io::detail
