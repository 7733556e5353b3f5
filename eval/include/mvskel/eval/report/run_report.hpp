#pragma once
// One evaluation run's results and the folder they are written to (docs/metrics.md): report.json
// with every figure, CSV tables, a Markdown report. Every file is written atomically
// (core/io/atomic_file.hpp).
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"

namespace mvskel::eval::report {

// Everything one evaluation run produced, per method ("UKF", "MAF_30", ...).
struct RunReport {
  std::string title;
  std::map<std::string, metrics::PoseSummary> pose;        // by method
  std::map<std::string, metrics::MotSummary> tracking;     // by method
  nlohmann::json info = nlohmann::json::object(); // scene, seed, camera count, latency... as given
  // Figures for the Markdown report: caption and path relative to the report's folder.
  std::vector<std::pair<std::string, std::string>> figures;
};

// Writes report.json, pose_joints.csv, tracking.csv, report.md into `dir` (created if needed).
void write_run_report(const std::filesystem::path& dir, const RunReport& r);

}  // namespace mvskel::eval::report
