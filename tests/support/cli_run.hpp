#pragma once
// Running the built `mvskel` program from a test: its exit code and everything it printed.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mvskel/core/io/read_file.hpp"

namespace mvskel::test {

inline const std::string kMvskelBinary = MVSKEL_BINARY_DIR "/bin/mvskel";

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `mvskel ARGS` through the shell (ARGS already quoted where needed).
inline CommandResult run(const std::string& args) {
  CommandResult r;
  const std::string cmd = "'" + kMvskelBinary + "' " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string shell_arg(const std::filesystem::path& p) {
  std::string quoted = "'";  // appended piecewise: GCC 12 warns (-Warray-bounds) on "'" + s + "'" inlined
  quoted += p.string();
  quoted += '\'';
  return quoted;
}

inline std::string read_text(const std::filesystem::path& p) { return core::io::read_file(p).value_or(""); }

}  // namespace mvskel::test
