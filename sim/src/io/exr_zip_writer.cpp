#include "exr_zip_writer.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <OpenEXR/openexr.h>
#include <libdeflate.h>

namespace mvskel::sim::io::detail {
namespace {

// Scanlines per ZIP block (OpenEXR file layout, "Compression": ZIP_COMPRESSION).
constexpr int kZipBlockRows = 16;

struct CompressorFree {
  void operator()(libdeflate_compressor* c) const noexcept { libdeflate_free_compressor(c); }
};
struct ContextFinish {
  void operator()(exr_context_t c) const noexcept { exr_finish(&c); }
};

void check(exr_result_t r, const std::filesystem::path& path, const char* step) {
  if (r != EXR_ERR_SUCCESS)
    throw std::runtime_error("cannot write " + path.string() + ": OpenEXR " + step + ": " +
                             exr_get_default_error_message(r));
}
void quiet(exr_const_context_t, exr_result_t, const char*) {}  // check() reports every failure

// OpenEXR's ZIP pre-pass (ImfZip.cpp): the bytes at even offsets, then those at odd offsets,
// then each byte replaced by its difference to the one before (+128), so the smooth high bytes
// of neighbouring floats become runs that deflate codes well.
void zip_predict(const std::uint8_t* raw, std::size_t n, std::uint8_t* out) {
  const std::size_t half = (n + 1) / 2;
  for (std::size_t i = 0; i < n / 2; ++i) {
    out[i] = raw[2 * i];
    out[half + i] = raw[2 * i + 1];
  }
  if (n % 2 == 1) out[half - 1] = raw[n - 1];
  // Backwards, so each byte's left neighbour is still the unpredicted one.
  for (std::size_t i = n - 1; i > 0; --i) out[i] = static_cast<std::uint8_t>(out[i] - out[i - 1] + 128);
}

}  // namespace

void write_zip_exr(const std::filesystem::path& path, const cv::Mat& depth_m, const char* channel, int level) {
  if (depth_m.type() != CV_32FC1 || depth_m.empty() || !depth_m.isContinuous())
    throw std::invalid_argument("write_zip_exr: expected a continuous, non-empty CV_32FC1 image");
  if (level < 0 || level > 12) throw std::invalid_argument("write_zip_exr: level must be in 0-12");
  const std::unique_ptr<libdeflate_compressor, CompressorFree> deflater(libdeflate_alloc_compressor(level));
  if (!deflater) throw std::bad_alloc();

  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = quiet;
  exr_context_t raw_context = nullptr;
  check(exr_start_write(&raw_context, path.c_str(), EXR_WRITE_FILE_DIRECTLY, &init), path, "open");
  std::unique_ptr<std::remove_pointer_t<exr_context_t>, ContextFinish> context(raw_context);
  int part = 0;
  check(exr_add_part(raw_context, "", EXR_STORAGE_SCANLINE, &part), path, "part");
  check(exr_initialize_required_attr_simple(raw_context, part, depth_m.cols, depth_m.rows, EXR_COMPRESSION_ZIP),
        path, "header");
  check(exr_add_channel(raw_context, part, channel, EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1), path,
        "channel");
  check(exr_write_header(raw_context), path, "header");

  // EXR samples are little-endian, as on every platform this project builds for.
  static_assert(std::endian::native == std::endian::little, "EXR FLOAT samples are written from memory as is");
  const std::size_t row_bytes = sizeof(float) * static_cast<std::size_t>(depth_m.cols);
  std::vector<std::uint8_t> predicted(row_bytes * kZipBlockRows);
  std::vector<std::uint8_t> packed(libdeflate_zlib_compress_bound(deflater.get(), predicted.size()));
  for (int y = 0; y < depth_m.rows; y += kZipBlockRows) {
    const std::size_t n = row_bytes * static_cast<std::size_t>(std::min(kZipBlockRows, depth_m.rows - y));
    const auto* raw = depth_m.ptr<std::uint8_t>(y);
    zip_predict(raw, n, predicted.data());
    const std::size_t size = libdeflate_zlib_compress(deflater.get(), predicted.data(), n, packed.data(), packed.size());
    // A block that does not shrink is stored raw, as OpenEXR's writer does; readers tell the two
    // apart by the block's size.
    if (size > 0 && size < n) check(exr_write_scanline_chunk(raw_context, part, y, packed.data(), size), path, "block");
    else check(exr_write_scanline_chunk(raw_context, part, y, raw, n), path, "block");
  }
  exr_context_t finished = context.release();
  check(exr_finish(&finished), path, "finish");  // writes the chunk offset table
}

}  // namespace mvskel::sim::io::detail
