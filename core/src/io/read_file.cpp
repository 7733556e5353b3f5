#include "mvskel/core/io/read_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mvskel/core/error.hpp"

namespace mvskel::core::io {

std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

namespace {
// Reads are this large: a few lines of a detections file, few enough system calls per megabyte.
constexpr std::size_t kChunkBytes = 1 << 16;
}  // namespace

LineReader::LineReader(const std::filesystem::path& path, std::size_t max_line_bytes)
    : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)), max_line_bytes_(max_line_bytes),
      buffer_(kChunkBytes) {
  if (fd_ < 0) throw InputError(SourceMark{path.string(), 0, 0}, std::string("cannot open file: ") + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd_, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd_);
    throw InputError(SourceMark{path.string(), 0, 0}, "is a folder, not a file");
  }
}

LineReader::~LineReader() { ::close(fd_); }

bool LineReader::next(std::string& line) {
  line.clear();
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const char* newline = static_cast<const char*>(std::memchr(start, '\n', end_ - begin_));
    const std::size_t take = newline ? static_cast<std::size_t>(newline - start) : end_ - begin_;
    if (line.size() + take > max_line_bytes_)
      throw InputError(SourceMark{path_.string(), line_number_ + 1, 0},
                       "line longer than " + std::to_string(max_line_bytes_) + " bytes (the limit of this file kind)");
    line.append(start, take);
    if (newline) {
      begin_ += take + 1;
      break;
    }
    begin_ = end_ = 0;
    if (eof_) {
      if (line.empty()) return false;  // no text after the last newline
      break;
    }
    // read(2) returns what has arrived (a pipe's writer may still be writing), 0 at the end.
    ssize_t n = 0;
    do n = ::read(fd_, buffer_.data(), buffer_.size());
    while (n < 0 && errno == EINTR);
    if (n < 0) throw std::runtime_error("reading " + path_.string() + " failed: " + std::strerror(errno));
    end_ = static_cast<std::size_t>(n);
    eof_ = n == 0;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ++line_number_;
  return true;
}

}  // namespace mvskel::core::io
