#pragma once
// Subcommand registration for the `mvskel` program. Each cmd_*.cpp defines one subcommand and
// registers it with a static Registration object; main() builds the CLI11 app from the registry.
// (The program is linked from object files, not a static library, so the registrations are kept.)
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace mvskel::cli {

struct Subcommand {
  std::string name;
  std::string description;
  // Adds options to `app` and returns the action to run once parsing succeeded; the action
  // returns the process exit code.
  std::function<std::function<int()>(CLI::App& app)> setup;
};

std::vector<Subcommand>& registry();

struct Registration {
  explicit Registration(Subcommand s) { registry().push_back(std::move(s)); }
};

}  // namespace mvskel::cli
