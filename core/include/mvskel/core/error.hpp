#pragma once
// Errors for bad input. Every error that a user can cause names the file, line, column and field,
// so the CLI can print one line `scene.yaml:12:5: message` and exit non-zero.
#include <stdexcept>
#include <string>

namespace mvskel::core {

// Where in an input file something came from. line and column are 1-based; 0 means unknown.
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
};

// "file:line:col" (or "file" alone when the position is unknown).
std::string to_string(const SourceMark& mark);

// Bad user input: malformed file, missing asset, value out of range, unknown name...
class InputError : public std::runtime_error {
 public:
  InputError(SourceMark where, const std::string& message);
  explicit InputError(const std::string& message);  // no file involved (e.g. a command-line value)

  const SourceMark& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceMark where_;
  std::string message_;
};

}  // namespace mvskel::core
