// `mvskel sweep` (docs/sweep.md): sweep files read strictly (errors at sweep.yaml:LINE:COL naming
// the path or value), the grid and its patched scenes, and end to end through the built program
// on scenes/ci_tiny.yaml cut to a fraction of a second: rows and columns, a parameter that changes
// the result, resume, and byte-identical CSVs between -j 1 and -j 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mvskel/pipeline/sweep_file.hpp"
#include "mvskel/pipeline/sweep_point.hpp"
#include "mvskel/pipeline/sweep_run.hpp"
#include "mvskel/pipeline/sweep_table.hpp"
#include "support/cli_run.hpp"

namespace mvskel::pipeline {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::CommandResult;
using test::kMvskelBinary;
using test::read_text;
using test::run;

using test::kTinyScene;

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

class SweepFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mvskel_sweep_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // The InputError message of loading and validating `text`, or "" when it passes.
  std::string error_of(const std::string& text) {
    const fs::path file = write("sweep.yaml", text);
    try {
      const pipeline::SweepSpec spec = pipeline::load_sweep(file);
      pipeline::validate_sweep(spec, pipeline::expand_grid(spec));
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  }
  // The error of a sweep on ci_tiny with one axis `path` over `values` (a YAML list).
  std::string axis_error(const std::string& path, const std::string& values) {
    return error_of("scene: " + kTinyScene + "\naxes:\n  - path: " + path + "\n    values: " + values + "\n");
  }
  std::string file_label() const { return (dir_ / "sweep.yaml").string(); }

  fs::path dir_;
};

TEST_F(SweepFiles, GridIsTheProductInFileOrderWithSeedsFastest) {
  const fs::path file = write("sweep.yaml", "scene: " + kTinyScene + "\nseeds: [3, 4]\naxes:\n"
                                            "  - {path: 'cameras[*].sensor.depth.axial_scale', values: [0, 1, 2]}\n"
                                            "  - {camera_count: [1, 2]}\n");
  const pipeline::SweepSpec spec = pipeline::load_sweep(file);
  const std::vector<pipeline::SweepPoint> points = pipeline::expand_grid(spec);
  ASSERT_EQ(points.size(), 12u);
  EXPECT_EQ(points[1].value_index, (std::vector<std::size_t>{0, 0}));
  EXPECT_EQ(points[1].seed_index, 1);
  EXPECT_EQ(points[2].value_index, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(points[11].value_index, (std::vector<std::size_t>{2, 1}));
  // Run ids are distinct and depend on the parameters only.
  std::set<std::string> ids;
  for (const auto& p : points) ids.insert(p.run_id);
  EXPECT_EQ(ids.size(), points.size());
  EXPECT_EQ(pipeline::expand_grid(pipeline::load_sweep(file))[5].run_id, points[5].run_id);
}

TEST_F(SweepFiles, PatchedSceneCarriesTheValuesAndKeepsTheFirstCameras) {
  const fs::path file = write("sweep.yaml", "scene: " + kTinyScene + "\nduration_s: 0.25\nseeds: [9]\naxes:\n"
                                            "  - {path: 'cameras[*].sensor.depth.axial_scale', values: [3.5]}\n"
                                            "  - {camera_count: [1]}\n"
                                            "  - {path: detector.simulated.preset, values: [harsh]}\n");
  const pipeline::SweepSpec spec = pipeline::load_sweep(file);
  const pipeline::SweepPoint point = pipeline::expand_grid(spec).at(0);
  const sim::scene::Scene scene = pipeline::load_point_scene(spec, point);
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.cameras[0].name, "C0");
  EXPECT_EQ(scene.seed, 9u);
  EXPECT_DOUBLE_EQ(scene.duration_s, 0.25);
  const std::string text = pipeline::patched_scene_text(spec, point);
  EXPECT_THAT(text, HasSubstr("axial_scale: 3.5"));
  EXPECT_THAT(text, HasSubstr("preset: harsh"));
}

TEST_F(SweepFiles, UnknownPathNamesTheSweepFileLineColumnAndPath) {
  const std::string e = axis_error("cameras[*].sensor.depth.axial_scal", "[1, 2]");
  EXPECT_THAT(e, HasSubstr(file_label() + ":3:11: "));
  EXPECT_THAT(e, HasSubstr("cameras[*].sensor.depth.axial_scal"));
  EXPECT_THAT(e, HasSubstr("axial_scale"));  // the loader's suggestion
}

TEST_F(SweepFiles, UnknownDetectorFieldIsCaughtBeforeAnyRun) {
  const std::string e = axis_error("detector.simulated.presett", "[harsh]");
  EXPECT_THAT(e, HasSubstr(file_label() + ":3:11: path 'detector.simulated.presett' is not a field"));
}

TEST_F(SweepFiles, BadValueGetsTheLoadersErrorAtTheValue) {
  const std::string e = axis_error("cameras[*].sensor.depth.axial_scale", "[1, -4]");
  EXPECT_THAT(e, HasSubstr(file_label() + ":4:17: "));
  EXPECT_THAT(e, HasSubstr("-4"));
  EXPECT_THAT(e, HasSubstr("axial_scale"));
}

TEST_F(SweepFiles, EmptyValuesMissingSceneAndIndexPastTheEnd) {
  EXPECT_THAT(error_of("scene: " + kTinyScene + "\naxes:\n  - path: people[0].motion.speed\n    values: []\n"),
              HasSubstr(file_label() + ":4:13: axes[0].values: axis 'people[0].motion.speed': empty list of values"));
  EXPECT_THAT(error_of("scene: nowhere.yaml\naxes:\n  - {camera_count: [1]}\n"),
              HasSubstr(file_label() + ":1:8: scene: base scene 'nowhere.yaml' not found"));
  EXPECT_THAT(error_of("scene: " + kTinyScene + "\naxes:\n  - path: people[3].motion.speed\n    values: [2]\n"),
              HasSubstr(file_label() + ":3:11: path 'people[3].motion.speed': index 3 past the end of 'people'"));
  EXPECT_THAT(error_of("scene: " + kTinyScene + "\naxes:\n  - camera_count: [1, 5]\n"),
              HasSubstr(file_label() + ":3:23: camera_count 5: the base scene has 2 cameras"));
  EXPECT_THAT(error_of("scene: " + kTinyScene + "\naxes:\n  - path: cameras[*].clock..rate_hz\n    values: [2]\n"),
              HasSubstr(file_label() + ":3:11: bad parameter path"));
  EXPECT_THAT(error_of("scene: " + kTinyScene + "\naxes:\n  - {name: seed, path: seed, values: [1]}\n"),
              HasSubstr(file_label() + ":3:5: axes[0]: axis name 'seed' is taken"));
  EXPECT_THAT(error_of("scene: " + kTinyScene + "\naxes:\n  - {path: duration_s, values: [1]}\n  - {name: d2, path: duration_s, values: [2]}\n"),
              HasSubstr(file_label() + ":4:22: path 'duration_s' is already an axis"));
  EXPECT_EQ(error_of("scene: " + kTinyScene + "\naxes:\n  - path: people[0].motion.speed\n    values: [0.5, 2]\n"), "");
}

// End to end: 2 noise scales x 2 camera counts on ci_tiny cut to 0.3 s.
class SweepCli : public SweepFiles {};

TEST_F(SweepCli, RunsResumesAndIsIndependentOfJobs) {
  const fs::path sweep = write("tiny.yaml", "scene: " + kTinyScene + "\nduration_s: 0.3\naxes:\n"
                                            "  - {name: noise, path: 'cameras[*].sensor.depth.axial_scale', values: [0, 40]}\n"
                                            "  - {name: cams, camera_count: [1, 2]}\n");
  const CommandResult first = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "a").string() + "' -j 2");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, HasSubstr("skipped 0 finished runs, 4 to run"));

  const auto rows = read_csv(dir_ / "a" / "results.csv");
  ASSERT_EQ(rows.size(), 5u) << read_text(dir_ / "a" / "results.csv");
  const std::vector<std::string>& header = rows[0];
  ASSERT_GE(header.size(), 5u);
  EXPECT_EQ(header[0], "run");
  EXPECT_EQ(header[3], "noise");
  EXPECT_EQ(header[4], "cams");
  for (const char* col : {"UKF_mpjpe_mm", "MAF_30_mpjpe_mm", "raw_mpjpe_mm", "UKF_reproj_c0_px", "UKF_pck100",
                          "UKF_coverage", "mota", "idf1", "id_switches", "captures"})
    EXPECT_NE(std::find(header.begin(), header.end(), col), header.end()) << col;
  EXPECT_EQ(std::find(header.begin(), header.end(), "wall_s"), header.end());
  for (const auto& r : rows) EXPECT_EQ(r.size(), header.size());
  const auto col = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  // Grid order: noise 0 cams 1, noise 0 cams 2, noise 40 cams 1, noise 40 cams 2.
  EXPECT_EQ(rows[1][3], "0");
  EXPECT_EQ(rows[2][4], "2");
  EXPECT_EQ(rows[3][3], "40");
  // More cameras, more captures; more depth noise, a different UKF MPJPE.
  EXPECT_GT(std::stod(rows[2][col("captures")]), std::stod(rows[1][col("captures")]));
  ASSERT_FALSE(rows[2][col("UKF_mpjpe_mm")].empty());
  ASSERT_FALSE(rows[4][col("UKF_mpjpe_mm")].empty());
  EXPECT_NE(rows[2][col("UKF_mpjpe_mm")], rows[4][col("UKF_mpjpe_mm")]);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "plot_UKF_mpjpe_mm_vs_noise.png"));
  EXPECT_TRUE(fs::exists(dir_ / "a" / "plot_mota_vs_cams.png"));

  // Resume: nothing is redone, the result files stay as they were.
  std::map<fs::path, fs::file_time_type> mtimes;
  for (const auto& e : fs::directory_iterator(dir_ / "a" / "runs")) mtimes[e.path()] = fs::last_write_time(e.path());
  EXPECT_EQ(mtimes.size(), 4u);
  const CommandResult second = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "a").string() + "' -j 2");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_THAT(second.output, HasSubstr("skipped 4 finished runs, 0 to run"));
  for (const auto& [p, t] : mtimes) EXPECT_EQ(fs::last_write_time(p), t) << p;

  // A result whose parameters do not match (here: a damaged file) is run again.
  const fs::path one = mtimes.begin()->first;
  std::ofstream(one) << "{}";
  const CommandResult third = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "a").string() + "' -j 1");
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_THAT(third.output, HasSubstr("skipped 3 finished runs, 1 to run"));

  // Determinism: -j 1 into a fresh folder gives the same bytes.
  const CommandResult serial = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "b").string() + "' -j 1");
  ASSERT_EQ(serial.exit_code, 0) << serial.output;
  EXPECT_EQ(read_text(dir_ / "a" / "results.csv"), read_text(dir_ / "b" / "results.csv"));
  EXPECT_EQ(read_text(dir_ / "a" / "plot_UKF_mpjpe_mm_vs_noise.png"), read_text(dir_ / "b" / "plot_UKF_mpjpe_mm_vs_noise.png"));
}

// A job list run by GNU parallel (on localhost: `--sshlogin :`) and gathered gives the table a
// local sweep gives, byte for byte.
TEST_F(SweepCli, AJobListRunByGnuParallelGathersIntoTheSameTable) {
  if (!fs::exists("/usr/bin/parallel")) GTEST_FAIL() << "GNU parallel is missing: run tools/install-deps.sh";
  const fs::path sweep = write("tiny.yaml", "scene: " + kTinyScene + "\nduration_s: 0.3\naxes:\n"
                                            "  - {name: noise, path: 'cameras[*].sensor.depth.axial_scale', values: [0, 40]}\n");
  const fs::path jobs = dir_ / "jobs.txt";
  const CommandResult list = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "p").string() + "' --jobs-file '" +
                                 jobs.string() + "'");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_THAT(list.output, HasSubstr("2 jobs written"));
  std::istringstream lines(read_text(jobs));
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) EXPECT_THAT(line, HasSubstr(" sweep-run "));
  EXPECT_EQ(n, 2);

  // Nothing ran yet: gathering says which runs are missing.
  const CommandResult early = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "p").string() + "' --gather");
  EXPECT_EQ(early.exit_code, 1) << early.output;
  EXPECT_THAT(early.output, HasSubstr("2 of 2 runs not finished"));

  const std::string parallel = "parallel --will-cite --sshlogin : -j 2 < '" + jobs.string() + "' 2>&1";
  ASSERT_EQ(std::system(parallel.c_str()), 0);
  const CommandResult gathered = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "p").string() + "' --gather");
  ASSERT_EQ(gathered.exit_code, 0) << gathered.output;
  EXPECT_THAT(gathered.output, HasSubstr("(2 rows)"));

  const CommandResult local = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "l").string() + "' -j 2");
  ASSERT_EQ(local.exit_code, 0) << local.output;
  EXPECT_EQ(read_text(dir_ / "p" / "results.csv"), read_text(dir_ / "l" / "results.csv"));
  // A rerun of the list finds nothing left to do.
  const CommandResult again = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "p").string() + "' --jobs-file '" +
                                  jobs.string() + "'");
  EXPECT_THAT(again.output, HasSubstr("0 jobs written"));
}

// Ctrl-C (SIGINT to mvskel sweep): exit 130, only whole result files, no temporaries; the same
// command then finishes the sweep.
TEST_F(SweepCli, InterruptLeavesOnlyWholeFilesAndResumes) {
  const fs::path sweep = write("int.yaml", "scene: " + kTinyScene + "\nduration_s: 0.3\naxes:\n"
                                           "  - {path: 'people[0].motion.speed', values: [0.5, 1, 2]}\n");
  const fs::path out = dir_ / "out";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(kMvskelBinary.c_str(), kMvskelBinary.c_str(), "sweep", sweep.c_str(), "-o", out.c_str(), "-j", "1",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Interrupt once the first run is in flight (its log exists), before the sweep can finish.
  for (int i = 0; i < 600 && !fs::exists(out / "runs"); ++i) ::usleep(10000);
  ::usleep(200000);
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::size_t whole = 0;
  for (const fs::path& d : {out, out / "runs"})
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      EXPECT_NE(name[0], '.') << "temporary left behind: " << e.path();
      if (e.path().extension() == ".json") {
        EXPECT_TRUE(nlohmann::json::accept(read_text(e.path()))) << "not whole JSON: " << e.path();
        ++whole;
      }
    }
  EXPECT_LT(whole, 3u);
  EXPECT_EQ(read_csv(out / "results.csv").size(), whole + 1);
  const CommandResult rest = run("sweep '" + sweep.string() + "' -o '" + out.string() + "'");
  ASSERT_EQ(rest.exit_code, 0) << rest.output;
  EXPECT_THAT(rest.output, HasSubstr("skipped " + std::to_string(whole) + " finished runs"));
  EXPECT_EQ(read_csv(out / "results.csv").size(), 4u);
}

TEST_F(SweepCli, CheckListsTheRunsAndRunsNothing) {
  const fs::path sweep = write("check.yaml", "scene: " + kTinyScene + "\nseeds: [1, 2]\naxes:\n"
                                             "  - {path: 'people[0].motion.speed', values: [0.5, 2]}\n");
  const CommandResult r = run("sweep '" + sweep.string() + "' --check -o '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("4 runs: people[0].motion.speed (2) x seeds (2)"));
  EXPECT_THAT(r.output, HasSubstr("people[0].motion.speed = 2, seed 2\nOK"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(SweepCli, BadSweepFileStopsBeforeAnyRunWithExitCode2) {
  const fs::path sweep = write("bad.yaml", "scene: " + kTinyScene + "\naxes:\n"
                                           "  - path: cameras[*].sensor.depth.axial_scale\n"
                                           "    values: [1, oops]\n");
  const CommandResult r = run("sweep '" + sweep.string() + "' -o '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(sweep.string() + ":4:17: "));
  EXPECT_THAT(r.output, HasSubstr("oops"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "runs"));
}

}  // namespace
}  // namespace mvskel::pipeline
