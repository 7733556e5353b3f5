#include "mvskel/core/error.hpp"

namespace mvskel::core {

std::string to_string(const SourceMark& mark) {
  std::string s = mark.file.empty() ? std::string("<input>") : mark.file;
  if (mark.line > 0) {
    s += ':';
    s += std::to_string(mark.line);
    if (mark.column > 0) {
      s += ':';
      s += std::to_string(mark.column);
    }
  }
  return s;
}

InputError::InputError(SourceMark where, const std::string& message)
    : std::runtime_error(to_string(where) + ": " + message), where_(std::move(where)), message_(message) {}

InputError::InputError(const std::string& message) : std::runtime_error(message), message_(message) {}

}  // namespace mvskel::core
