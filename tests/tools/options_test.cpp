// Command-line options shared by the subcommands: numeric checks whose errors name the option and
// the value, and --cameras as a comma-separated list.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "support/cli_run.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;
using test::run;
using test::shell_arg;

const std::string kScene = MVSKEL_SOURCE_DIR "/scenes/ci_tiny.yaml";

TEST(Options, ANumberOutOfRangeNamesTheOptionAndTheValue) {
  for (const auto& [args, message] : std::initializer_list<std::pair<std::string, std::string>>{
           {"bench " + shell_arg(kScene) + " --duration -1", "--duration: must be > 0, got -1"},
           {"bench " + shell_arg(kScene) + " --duration soon", "--duration: expected a finite number, got 'soon'"},
           {"render " + shell_arg(kScene) + " -o x --frames 0", "--frames: must be > 0, got 0"},
           {"paper-table --duration 0", "--duration: must be > 0, got 0"},
       }) {
    const test::CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;  // bad input, as the docs promise
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
}

TEST(Options, CamerasAreACommaSeparatedList) {
  const fs::path dir = fs::temp_directory_path() / ("mvskel_cli_options_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const test::CommandResult one =
      run("render " + shell_arg(kScene) + " -o " + shell_arg(dir / "one") + " --frames 1 --cameras C2");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_FALSE(fs::exists(dir / "one" / "C0" / "colour"));  // calibration is written for all
  EXPECT_TRUE(fs::exists(dir / "one" / "C2" / "colour"));
  const test::CommandResult both =
      run("render " + shell_arg(kScene) + " -o " + shell_arg(dir / "both") + " --frames 1 --cameras C0,C2");
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_TRUE(fs::exists(dir / "both" / "C0" / "colour"));
  EXPECT_TRUE(fs::exists(dir / "both" / "C2" / "colour"));
  const test::CommandResult unknown = run("bench " + shell_arg(kScene) + " --duration 0.1 --cameras C0,C9");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("C9"), std::string::npos) << unknown.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mvskel::cli
