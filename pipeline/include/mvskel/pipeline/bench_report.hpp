#pragma once
// A bench run's results for people: the report folder and the terminal summary.
#include <filesystem>
#include <optional>
#include <string>

#include "mvskel/pipeline/bench.hpp"

namespace mvskel::pipeline {

// The two reports a person opens: report.md, and report.html where it was written.
struct BenchReportFiles {
  std::filesystem::path markdown;
  std::optional<std::filesystem::path> html;
};

// JSON (every figure), CSV tables, Markdown report with PNG plots and report.html (the 3D playback
// and interactive charts; skipped with one line on stderr when its libraries are not installed),
// into `dir` (atomically, file by file). Returns the paths of report.md and report.html.
BenchReportFiles write_bench_report(const std::filesystem::path& dir, const BenchResult& result);

// A terminal summary: per method MPJPE, reprojection error on C0, PCK, coverage; MOTA, IDF1, id
// switches; latency and stage times.
std::string bench_summary(const BenchResult& result);

}  // namespace mvskel::pipeline
