#include "png_encode.hpp"

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include <png.h>
#include <zlib.h>

namespace mvskel::core::io::detail {
namespace {

// What libpng's callbacks reach through their user pointers. Plain data: libpng reports an
// error by longjmp out of its own frames back to encode_rows, so nothing on the way may need
// a destructor.
struct PngSink {
  std::string* bytes = nullptr;
  bool out_of_memory = false;
  char error[256] = {};
};

void append_bytes(png_structp png, png_bytep data, png_size_t n) noexcept {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  try {
    sink->bytes->append(reinterpret_cast<const char*>(data), n);
  } catch (...) {  // an exception may not cross libpng's C frames
    sink->out_of_memory = true;
  }
  if (sink->out_of_memory) png_error(png, "out of memory for the encoded file");
}
void no_flush(png_structp) noexcept {}
[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::strncpy(sink->error, message, sizeof sink->error - 1);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) noexcept {}  // libpng warns only of settings it adjusts

int libpng_filter(PngFilter filter) {
  switch (filter) {
    case PngFilter::None: return PNG_FILTER_NONE;
    case PngFilter::Sub: return PNG_FILTER_SUB;
    case PngFilter::Up: return PNG_FILTER_UP;
    case PngFilter::Adaptive: return PNG_ALL_FILTERS;
  }
  return PNG_ALL_FILTERS;
}
int zlib_strategy(PngStrategy strategy) {
  switch (strategy) {
    case PngStrategy::Default: return Z_DEFAULT_STRATEGY;
    case PngStrategy::HuffmanOnly: return Z_HUFFMAN_ONLY;
    case PngStrategy::Rle: return Z_RLE;
  }
  return Z_DEFAULT_STRATEGY;
}

// Returns false with sink.error set when libpng failed. Only plain data lives in this frame.
bool encode_rows(const cv::Mat& image, int zlib_level, PngStrategy strategy, PngFilter filter, PngSink& sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (png == nullptr) {
    std::strncpy(sink.error, "cannot create libpng's write state", sizeof sink.error - 1);
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, append_bytes, no_flush);
  const int channels = image.channels();
  const int colour_type = channels == 1 ? PNG_COLOR_TYPE_GRAY : channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows),
               static_cast<int>(image.elemSize1() * 8), colour_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, libpng_filter(filter));
  png_set_compression_level(png, zlib_level);
  png_set_compression_strategy(png, zlib_strategy(strategy));
  png_write_info(png, info);
  if (channels >= 3) png_set_bgr(png);               // OpenCV's BGR(A) order
  if (image.elemSize1() == 2) png_set_swap(png);     // PNG's 16-bit samples are big-endian (ISO/IEC 15948, 7.1)
  for (int v = 0; v < image.rows; ++v) png_write_row(png, image.ptr<png_byte>(v));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encode_png(const cv::Mat& image, int zlib_level, PngStrategy strategy, PngFilter filter) {
  const int depth = image.depth(), channels = image.channels();
  if (image.empty() || (depth != CV_8U && depth != CV_16U) || (channels != 1 && channels != 3 && channels != 4))
    throw std::invalid_argument("encode_png: expected a non-empty 8- or 16-bit image of 1, 3 or 4 channels");
  if (zlib_level < 0 || zlib_level > 9) throw std::invalid_argument("encode_png: zlib_level must be in 0-9");
  std::string bytes;
  // Room for the raw samples and the filter byte of each row: one allocation for any image that
  // does not compress (the colour frames at zlib level 0).
  bytes.reserve(image.total() * image.elemSize() + static_cast<std::size_t>(image.rows) + 1024);
  PngSink sink;
  sink.bytes = &bytes;
  if (!encode_rows(image, zlib_level, strategy, filter, sink)) {
    if (sink.out_of_memory) throw std::bad_alloc();
    throw std::runtime_error(std::string("libpng: ") + sink.error);
  }
  return bytes;
}

}  // namespace mvskel::core::io::detail
