// Atomic file output (HELPERS.md: write to a temp file in the same folder, then rename).
#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {

namespace fs = std::filesystem;

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& writer) {
  // Reports go into a folder the caller made: a missing one is the caller's mistake, not ours to
  // create (core's write_via_temp would create it).
  if (path.has_parent_path() && !fs::is_directory(path.parent_path()))
    throw core::InputError(core::SourceMark{path.string(), 0, 0}, "folder does not exist: " + path.parent_path().string());
  core::io::write_via_temp(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw core::InputError(core::SourceMark{path.string(), 0, 0}, "cannot create " + tmp.string());
    writer(out);
    out.flush();
    if (!out) throw core::InputError(core::SourceMark{path.string(), 0, 0}, "write failed");
  });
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
    throw core::InputError(core::SourceMark{path.string(), 0, 0}, "cannot encode the image as PNG");
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace mvskel::eval::report
