// mvskel: the one command-line program. Subcommands live in cmd_*.cpp, one file each.
#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "mvskel/core/error.hpp"
#include "interrupt.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
std::vector<Subcommand>& registry() {
  static std::vector<Subcommand> r;
  return r;
}
}  // namespace mvskel::cli

int main(int argc, char** argv) {
  using namespace mvskel::cli;
  CLI::App app{"mvskel: multi-view 3D body-pose tracking for RGB-D camera networks, and the "
               "Kinect v2 network simulator that tests it"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mvskel " MVSKEL_VERSION);

  auto& commands = registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (const auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions.emplace_back(sub, c.setup(*sub));
  }

  install_interrupt_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print what was asked and exit 0.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    // A bad command line is bad input: one line and exit 2 like every other (CLI11's own codes,
    // 105 for a failed check, are its internals, and its footer a second line).
    std::cerr << "mvskel: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const mvskel::core::InputError& e) {
    std::cerr << "mvskel: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mvskel: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
