#pragma once
// Reading the text inputs: whole files (scene, rig map, sweep and landmark files, JSON records)
// and files of lines (the JSON-lines streams), the latter with a bound on a line's length so that
// one huge line cannot take the machine's memory.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mvskel::core::io {

// The file's bytes, as they are; nullopt when it cannot be opened. Callers turn nullopt into an
// InputError in their own words (which file, what it was for).
std::optional<std::string> read_file(const std::filesystem::path& path);

// A text file read one line at a time (neither the '\n' nor a '\r' before it is kept). Works on
// regular files and on pipes (a FIFO, /dev/stdin): a line is returned as soon as it has arrived,
// so a stream can be consumed while another process writes it. Memory is a 64 KiB buffer plus the
// longest line, which is at most `max_line_bytes`.
class LineReader {
 public:
  // Opens `path`; an unreadable file is an InputError naming it.
  LineReader(const std::filesystem::path& path, std::size_t max_line_bytes);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line into `line`; false at the end of the file. A line longer than max_line_bytes is
  // an InputError naming file:line and the limit; a read error of the machine a runtime_error.
  bool next(std::string& line);
  // 1-based number of the line last returned.
  int line_number() const { return line_number_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t max_line_bytes_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // unread bytes of buffer_
  bool eof_ = false;
  int line_number_ = 0;
};

}  // namespace mvskel::core::io
