#pragma once
// Running the built `mvskel` program from a test: its exit code and everything it printed.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "mvskel/core/io/read_file.hpp"

namespace mvskel::test {

inline const std::string kMvskelBinary = MVSKEL_BINARY_DIR "/bin/mvskel";
// The smallest shipped scene (two cameras, one person), the one the command tests run.
inline const std::string kTinyScene = MVSKEL_SOURCE_DIR "/scenes/ci_tiny.yaml";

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

// A JSON file a command wrote (throws nlohmann::json::parse_error when it is missing or broken).
inline nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(read_text(p)); }

// An empty folder build/test-output/GROUP/NAME for one test's outputs.
inline std::filesystem::path fresh_output_dir(const std::string& group, const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(MVSKEL_BINARY_DIR) / "test-output" / group / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace mvskel::test
