#include "mvskel/core/io/read_file.hpp"

#include <fstream>
#include <sstream>

namespace mvskel::core::io {

std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

}  // namespace mvskel::core::io
