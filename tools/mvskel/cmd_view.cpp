// `mvskel view DIR`: the report folder's report.html (docs/report.md). Prints its absolute path
// and, where a desktop session is present ($DISPLAY or $WAYLAND_DISPLAY set), opens it in the
// desktop's browser with xdg-open; on a headless machine it only prints the path.
#include <spawn.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "mvskel/core/error.hpp"
#include "subcommand.hpp"

extern char** environ;

namespace mvskel::cli {
namespace {

namespace fs = std::filesystem;

bool desktop_present() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
    if (const char* v = std::getenv(name); v && *v) return true;
  return false;
}

// Starts `xdg-open path` without waiting: xdg-open may stay until the browser it started exits.
// Returns false when it could not be started (not installed).
bool xdg_open(const fs::path& path) {
  const std::string file = path.string();
  char program[] = "xdg-open";
  char* argv[] = {program, const_cast<char*>(file.c_str()), nullptr};
  pid_t pid = 0;
  return ::posix_spawnp(&pid, program, nullptr, nullptr, argv, environ) == 0;
}

int run(const std::string& dir) {
  const fs::path html = fs::absolute(fs::path(dir) / "report.html").lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(html, ec))
    throw core::InputError("view: " + dir + ": no report.html (write one with `mvskel bench SCENE -o " + dir +
                           "`; it needs the libraries tools/install-deps.sh installs)");
  std::cout << html.string() << "\n";
  if (desktop_present() && !xdg_open(html)) std::cerr << "mvskel view: xdg-open is not installed; open the path above\n";
  return 0;
}

const cli::Registration reg{{"view", "Print a report folder's report.html path and open it where a desktop is present",
  [](CLI::App& app) -> std::function<int()> {
    auto dir = std::make_shared<std::string>();
    app.add_option("dir", *dir, "Report folder (written by `mvskel bench -o DIR` or `mvskel launch -o DIR`)")->required();
    return [dir] { return run(*dir); };
  }}};

}  // namespace
}  // namespace mvskel::cli
