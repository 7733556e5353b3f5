// mvskel-render-worker: a Renderer in a process of its own, started by render::RendererProcess
// (sim/include/mvskel/sim/render/renderer_process.hpp says why). Not meant to be run by hand:
// its descriptors come from the process that starts it.
//
//   mvskel-render-worker --socket FD --request FD --depth FD --colour FD --parent PID
//
// Exit status: 0 when the starting process closed the socket, 1 when the socket broke, 2 for bad
// arguments or a parent that is already gone.
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "mvskel/sim/render/renderer_process.hpp"

int main(int argc, char** argv) {
  std::map<std::string, long> values;
  for (int i = 1; i + 1 < argc; i += 2) {
    const char* text = argv[i + 1];
    long value = 0;
    const auto [end, error] = std::from_chars(text, text + std::strlen(text), value);
    if (error != std::errc() || *end != '\0') {
      std::fprintf(stderr, "mvskel-render-worker: %s %s: not a number\n", argv[i], text);
      return 2;
    }
    values[argv[i]] = value;
  }
  for (const char* name : {"--socket", "--request", "--depth", "--colour", "--parent"})
    if (!values.count(name)) {
      std::fprintf(stderr, "mvskel-render-worker: %s is missing (it is started by mvskel, not by hand)\n", name);
      return 2;
    }
  if (getppid() != static_cast<pid_t>(values["--parent"])) return 2;  // the starting process ended already
  try {
    return mvskel::sim::render::serve_renderer_process(static_cast<int>(values["--socket"]), static_cast<int>(values["--request"]),
                                                       static_cast<int>(values["--depth"]), static_cast<int>(values["--colour"]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mvskel-render-worker: %s\n", e.what());
    return 1;
  }
}
