#include "mvskel/core/io/atomic_file.hpp"

#include <atomic>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "mvskel/core/error.hpp"

namespace mvskel::core::io {
namespace {

namespace fs = std::filesystem;

InputError write_error(const fs::path& path, const std::string& what) { return InputError({path.string()}, what); }

void ensure_parent(const fs::path& path) {
  if (!path.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw write_error(path, "cannot create the folder " + path.parent_path().string() + ": " + ec.message());
}

void rename_into_place(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw write_error(path, "cannot move the finished file into place: " + ec.message());
}

void write_encoded(const fs::path& path, const cv::Mat& image, const std::string& extension,
                   const std::vector<int>& params) {
  std::vector<uchar> bytes;
  if (image.empty() || !cv::imencode(extension, image, bytes, params))
    throw write_error(path, "cannot encode the image as " + extension.substr(1));
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

fs::path atomic_temp_path(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += path.stem().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += '_';
  name += std::to_string(counter++);
  name += path.extension().string();
  fs::path tmp = path;
  tmp.replace_filename(name);
  return tmp;
}

void write_via_temp(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  ensure_parent(path);
  const fs::path tmp = atomic_temp_path(path);
  try {
    write(tmp);
    if (!fs::exists(tmp)) throw write_error(path, "the writer produced no file");
    rename_into_place(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void write_file_atomic(const fs::path& path, const std::function<void(std::ostream&)>& writer) {
  write_via_temp(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw write_error(path, "cannot create " + tmp.string());
    writer(out);
    out.flush();
    if (!out) throw write_error(path, "write failed");
  });
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  write_file_atomic(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void write_png(const fs::path& path, const cv::Mat& image, int compression) {
  write_encoded(path, image, ".png", {cv::IMWRITE_PNG_COMPRESSION, compression});
}

void write_jpeg(const fs::path& path, const cv::Mat& bgr, int quality) {
  write_encoded(path, bgr, ".jpg", {cv::IMWRITE_JPEG_QUALITY, quality});
}

struct AtomicLineWriter::Impl {
  fs::path path, temp;
  std::ofstream out;
  bool committed = false;
};

AtomicLineWriter::AtomicLineWriter(const fs::path& path) : impl_(std::make_unique<Impl>()) {
  ensure_parent(path);
  impl_->path = path;
  impl_->temp = atomic_temp_path(path);  // unique: two writers of one target cannot collide
  impl_->out.open(impl_->temp, std::ios::binary | std::ios::trunc);
  if (!impl_->out) throw write_error(path, "cannot open for writing");
}

AtomicLineWriter::~AtomicLineWriter() {
  if (impl_->committed) return;
  impl_->out.close();
  std::error_code ec;
  fs::remove(impl_->temp, ec);
}

void AtomicLineWriter::write_line(std::string_view line) {
  impl_->out.write(line.data(), static_cast<std::streamsize>(line.size()));
  impl_->out.put('\n');
}

void AtomicLineWriter::commit() {
  impl_->out.close();
  if (!impl_->out) throw write_error(impl_->path, "write failed");
  rename_into_place(impl_->temp, impl_->path);
  impl_->committed = true;
}

}  // namespace mvskel::core::io
