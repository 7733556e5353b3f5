#pragma once
// The project's error rule, one for every library:
//  - What a user can cause (a malformed or out-of-range input file, a bad command-line value, an
//    output folder that cannot be written) is an InputError naming the file, line, column and
//    field, and the value where there is one: the CLI prints that one line
//    (`scene.yaml:12:5: cameras[0].clock.rate_hz: must be > 0, got 0`) and exits 2.
//  - A broken precondition of a function, which only a bug in mvskel can cause, is a
//    std::logic_error (std::invalid_argument for an argument).
//  - A failure of the machine rather than of the input (no OpenGL context, a child process that
//    cannot start) is a std::runtime_error.
//  The CLI prints the last two as `mvskel: error: ...` and exits 1.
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
