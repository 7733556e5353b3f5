#include "mvskel/core/io/atomic_file.hpp"

#include <atomic>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace mvskel::core::io {
namespace {

void ensure_parent(const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
}

}  // namespace

std::filesystem::path atomic_temp_path(const std::filesystem::path& path) {
  // Unique per process and call, in the target's folder so rename() stays on one file system.
  // The extension is kept so writers that pick a format by extension (cv::imwrite) still work.
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += path.stem().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += '_';
  name += std::to_string(counter++);
  name += path.extension().string();
  std::filesystem::path tmp = path;
  tmp.replace_filename(name);
  return tmp;
}

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
  write_via_temp(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + tmp.string() + " for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + path.string());
  });
}

void write_via_temp(const std::filesystem::path& path,
                    const std::function<void(const std::filesystem::path&)>& write) {
  ensure_parent(path);
  const std::filesystem::path tmp = atomic_temp_path(path);
  try {
    write(tmp);
    if (!std::filesystem::exists(tmp)) throw std::runtime_error("writer produced no file for " + path.string());
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

}  // namespace mvskel::core::io
