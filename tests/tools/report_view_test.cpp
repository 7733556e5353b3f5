// report.html as a user gets it: `mvskel bench -o DIR` on the tiny scene writes it; headless
// Chromium opens it from disk and the page passes report_browser_check.cjs (no console error,
// 3D drawn, the slider moves the skeletons, every chart has its series); `mvskel view DIR` prints
// its path, and opens it with xdg-open only where a desktop session is present.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include "mvskel/eval/report/report_html.hpp"
#include "support/cli_run.hpp"

namespace mvskel::cli {
namespace {

namespace fs = std::filesystem;
using test::run;
using test::shell_arg;

using test::kTinyScene;
const fs::path kChromium = "/usr/bin/chromium";

// One bench run shared by the tests of this file (the simulated backend: seconds, not minutes),
// in a folder of this process's own: ctest runs each test as a process, several at once.
class ReportView : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir("report_view", "bench_" + std::to_string(::getpid()));
    const test::CommandResult r = run("bench " + shell_arg(kTinyScene) + " --backend simulated --duration 1.5 -o " +
                                      shell_arg(dir_));
    bench_ok_ = r.exit_code == 0;
    bench_output_ = r.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override {
    ASSERT_TRUE(bench_ok_) << bench_output_;
    if (!fs::exists(eval::report::report_web_modules_dir() / "three"))
      GTEST_SKIP() << "no report.html: the npm cache " << eval::report::report_web_modules_dir()
                   << " is absent (tools/install-deps.sh)";
  }
  static fs::path dir_;
  static bool bench_ok_;
  static std::string bench_output_;
};
fs::path ReportView::dir_;
bool ReportView::bench_ok_ = false;
std::string ReportView::bench_output_;

TEST_F(ReportView, BenchWritesOneSelfContainedPage) {
  const std::string page = test::read_text(dir_ / "report.html");
  ASSERT_FALSE(page.empty());
  EXPECT_NE(page.find("<script type=\"importmap\">"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("/*MVSKEL_"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "report.md"));
  // bench names both reports, one line each.
  EXPECT_NE(bench_output_.find("report: " + (dir_ / "report.md").string() + "\n"), std::string::npos) << bench_output_;
  EXPECT_NE(bench_output_.find("report.html: " + (dir_ / "report.html").string() + "\n"), std::string::npos)
      << bench_output_;
}

TEST_F(ReportView, PageWorksInHeadlessChromium) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "no browser test: " << kChromium << " is absent (tools/install-deps.sh)";
  if (!fs::exists(eval::report::report_web_modules_dir() / "puppeteer-core"))
    GTEST_SKIP() << "no browser test: puppeteer-core is not in " << eval::report::report_web_modules_dir();
  const fs::path out = dir_ / "browser.txt";
  const std::string cmd = "timeout 120 node " + shell_arg(MVSKEL_SOURCE_DIR "/tests/tools/report_browser_check.cjs") + " " +
                          shell_arg(dir_ / "report.html") + " " + shell_arg(eval::report::report_web_modules_dir()) +
                          " " + shell_arg(kChromium) + " >" + shell_arg(out) + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string log = test::read_text(out);
  EXPECT_EQ(status, 0) << log;
  EXPECT_NE(log.find("report-browser-check: ok"), std::string::npos) << log;
}

TEST_F(ReportView, ViewPrintsThePathHeadless) {
  // Without the desktop variables, whatever session the test runs in.
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY '" + test::kMvskelBinary + "' view " + shell_arg(dir_) + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[512];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) output.append(buf, n);
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0);
  EXPECT_EQ(output, fs::absolute(dir_ / "report.html").lexically_normal().string() + "\n");
}

TEST_F(ReportView, ViewOpensTheReportWhereADesktopIsPresent) {
  // An xdg-open first on PATH that records what it was asked to open.
  const fs::path bin = dir_ / "fake_desktop";
  fs::create_directories(bin);
  const fs::path record = bin / "opened.txt";
  fs::remove(record);
  {
    std::ofstream s(bin / "xdg-open");
    s << "#!/bin/sh\necho \"$1\" > " << shell_arg(record) << "\n";
  }
  fs::permissions(bin / "xdg-open", fs::perms::owner_all);
  const std::string cmd = "env DISPLAY=:99 PATH=" + shell_arg(bin) + ":\"$PATH\" '" + test::kMvskelBinary + "' view " +
                          shell_arg(dir_) + " 2>&1";
  ASSERT_EQ(std::system((cmd + " >/dev/null").c_str()), 0);
  const std::string expected = fs::absolute(dir_ / "report.html").lexically_normal().string() + "\n";
  // xdg-open runs detached: wait (bounded) for its record.
  for (int i = 0; i < 100 && test::read_text(record).empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(test::read_text(record), expected);
}

TEST(ReportViewErrors, FolderWithoutReportIsOneInputErrorLine) {
  const fs::path empty = test::fresh_output_dir("report_view", "empty");
  const test::CommandResult r = run("view " + shell_arg(empty));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no report.html"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace
}  // namespace mvskel::cli
