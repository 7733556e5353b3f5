#include "mvskel/sim/io/image_io.hpp"

#include <cmath>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "exr_zip_writer.hpp"

namespace mvskel::sim::io {
namespace fs = std::filesystem;

void write_depth_exr(const fs::path& path, const cv::Mat& depth_m, int zip_level, ExrCompression compression) {
  if (depth_m.type() != CV_32FC1 || depth_m.empty())
    throw std::invalid_argument("write_depth_exr: expected a non-empty CV_32FC1 image for " + path.string());
  if (zip_level < 0 || zip_level > 9) throw std::invalid_argument("write_depth_exr: zip_level must be in 0-9");
  const cv::Mat img = depth_m.isContinuous() ? depth_m : depth_m.clone();
  core::io::write_via_temp(path, [&](const fs::path& tmp) {
    // One FLOAT channel named Y (luminance): OpenCV's EXR reader maps only R, G, B (and Y) to
    // image channels, so cv::imread(f, IMREAD_UNCHANGED) returns CV_32FC1 metres; a channel named
    // Z (the depth convention of renderers) reads there as an all-zero image, without an error.
    // Every OpenEXR tool reads any channel name. Each compression is lossless and deterministic;
    // the zip level is set here so the bytes do not follow a library default. ZIP blocks are
    // deflated by libdeflate at the same level (exr_zip_writer.hpp: less CPU than zlib's).
    if (compression == ExrCompression::Zip) {
      detail::write_zip_exr(tmp, img, kDepthExrChannel, zip_level);
      return;
    }
    Imf::Header header(img.cols, img.rows);
    header.compression() = compression == ExrCompression::None ? Imf::NO_COMPRESSION : Imf::RLE_COMPRESSION;
    header.channels().insert(kDepthExrChannel, Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(tmp.c_str(), header);
    Imf::FrameBuffer fb;
    fb.insert(kDepthExrChannel,
              Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(img.ptr<float>())),
                         sizeof(float), sizeof(float) * static_cast<std::size_t>(img.cols)));
    file.setFrameBuffer(fb);
    file.writePixels(img.rows);
  });
}

cv::Mat read_depth_exr(const fs::path& path) {
  if (!fs::exists(path)) throw core::InputError({path.string(), 0, 0}, "depth file not found");
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    if (!file.header().channels().findChannel(kDepthExrChannel))
      throw core::InputError({path.string(), 0, 0}, std::string("EXR has no '") + kDepthExrChannel + "' (depth) channel");
    cv::Mat depth(h, w, CV_32FC1, cv::Scalar(0));
    Imf::FrameBuffer fb;
    char* base = reinterpret_cast<char*>(depth.ptr<float>()) -
                 (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * w) *
                     static_cast<std::ptrdiff_t>(sizeof(float));
    fb.insert(kDepthExrChannel, Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<std::size_t>(w)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return depth;
  } catch (const core::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw core::InputError({path.string(), 0, 0}, std::string("cannot read EXR: ") + e.what());
  }
}

cv::Mat depth_to_mm16(const cv::Mat& depth_m) {
  CV_Assert(depth_m.type() == CV_32FC1);
  cv::Mat out(depth_m.size(), CV_16UC1);
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* in = depth_m.ptr<float>(v);
    std::uint16_t* o = out.ptr<std::uint16_t>(v);
    for (int u = 0; u < depth_m.cols; ++u) {
      const float z = in[u];
      o[u] = (std::isfinite(z) && z > 0) ? static_cast<std::uint16_t>(std::min(65535.0f, std::round(z * 1000.0f))) : 0;
    }
  }
  return out;
}

cv::Mat mm16_to_depth(const cv::Mat& depth_mm) {
  CV_Assert(depth_mm.type() == CV_16UC1);
  cv::Mat out;
  depth_mm.convertTo(out, CV_32FC1, 1e-3);
  return out;
}

cv::Mat read_image(const fs::path& path, int flags) {
  if (!fs::exists(path)) throw core::InputError({path.string(), 0, 0}, "image file not found");
  cv::Mat img = cv::imread(path.string(), flags);
  if (img.empty()) throw core::InputError({path.string(), 0, 0}, "cannot decode image");
  return img;
}

}  // namespace mvskel::sim::io
