// Atomic file output (HELPERS.md: write to a temp file in the same folder, then rename).
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/report.hpp"

namespace mvskel::eval {

namespace fs = std::filesystem;

namespace {
std::atomic<unsigned> g_temp_counter{0};

fs::path temp_path_for(const fs::path& path) {
  // Same folder as the target, so the rename stays on one file system and is atomic (POSIX rename).
  const std::string name = "." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(g_temp_counter.fetch_add(1));
  return path.parent_path() / name;
}
}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& writer) {
  const fs::path tmp = temp_path_for(path);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(SourceMark{path.string(), 0, 0}, "cannot create " + tmp.string());
      writer(out);
      out.flush();
      if (!out) throw InputError(SourceMark{path.string(), 0, 0}, "write failed");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw InputError(SourceMark{path.string(), 0, 0}, "cannot rename temp file: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void write_file_atomically(const fs::path& path, std::string_view contents) {
  write_file_atomically(path, [&](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); });
}

void write_png(const fs::path& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  // Fixed compression level and strategy: the encoder is then a pure function of the pixels.
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY,
                                   cv::IMWRITE_PNG_STRATEGY_DEFAULT};
  if (image.empty() || !cv::imencode(".png", image, bytes, params))
    throw InputError(SourceMark{path.string(), 0, 0}, "cannot encode the image as PNG");
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace mvskel::eval
