#pragma once
// Report writers for evaluation runs: JSON with every figure, CSV tables, a Markdown report, all
// written atomically (temp file in the same folder, then rename) so a crash or a throwing writer
// never leaves a partial file where a reader expects a finished one (docs/metrics.md).
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_metrics.hpp"

namespace mvskel::eval::report {

// Runs `writer` on a stream to `<dir>/.<name>.tmp-<pid>-<n>`, flushes, and renames it onto
// `path`. If the writer throws or the stream fails, the temp file is removed, `path` is left
// as it was, and the exception propagates (stream failures as InputError naming the file).
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer);
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);
// PNG with fixed encoder settings (same pixels -> same bytes), written atomically.
void write_png(const std::filesystem::path& path, const cv::Mat& image);

// Everything one evaluation run produced, per method ("UKF", "MAF_30", ...).
struct RunReport {
  std::string title;
  std::map<std::string, metrics::PoseSummary> pose;        // by method
  std::map<std::string, metrics::MotSummary> tracking;     // by method
  nlohmann::json info = nlohmann::json::object(); // scene, seed, camera count, latency... as given
  // Figures for the Markdown report: caption and path relative to the report's folder.
  std::vector<std::pair<std::string, std::string>> figures;
};

// JSON: NaN (metric undefined, e.g. no samples) is written as null.
nlohmann::json to_json(const metrics::RunningStats& s);   // {count, mean, std, min, max}
nlohmann::json to_json(const metrics::JointSummary& s, const std::vector<double>& pck_thresholds_mm);
nlohmann::json to_json(const metrics::PoseSummary& s);    // {steps, ..., overall: {...}, joints: {head: {...}, ...}}
nlohmann::json to_json(const metrics::MotSummary& s);
nlohmann::json to_json(const RunReport& r);
// Pretty-printed (2 spaces, keys sorted as nlohmann::json keeps them), atomically.
void write_json(const std::filesystem::path& path, const nlohmann::json& j);

// CSV (RFC 4180, '.' decimal point, empty cell for an undefined value, 6 significant digits).
// One row per method and joint (joint "all" for the pooled row):
// method,joint,truth,covered,coverage,reprojection_mean_px,reprojection_std_px,error_mean_mm,
// error_std_mm,pa_error_mean_mm,pa_error_std_mm,pck_<t>mm...
std::string pose_joints_csv(const std::map<std::string, metrics::PoseSummary>& by_method);
// One row per method: the MotSummary fields in declaration order (motp in metres).
std::string tracking_csv(const std::map<std::string, metrics::MotSummary>& by_method);
// One row per sample: method,stamp_s,truth_id,estimate_id,joint,error_mm,reprojection_px,nearest_camera_m
std::string samples_csv(const std::map<std::string, std::vector<metrics::PoseSample>>& by_method);

// A CSV cell: RFC 4180 quoting where needed.
std::string csv_escape(std::string_view field);
// Fixed decimals for reports ("nan" never appears: undefined values give `undefined`).
std::string format_fixed(double value, int decimals, std::string_view undefined = "-");

// The Markdown report: summary per method (MPJPE, PA-MPJPE, PCK, coverage, reprojection error),
// per-joint reprojection error and MPJPE tables (Table I's joints), tracking metrics, figures.
std::string markdown_report(const RunReport& r);

// The report's standard figures, written into `dir` as PNG and appended to r.figures:
//  error_time_<method>.png  position error over time per Table I joint (one per method),
//  error_distance.png       position error vs distance to the nearest camera, all methods,
//  error_joints.png         mean ± std position error per Table I joint, one bar per method,
//  tracks_<method>.png      track ids over time coloured by GT person (where tracking is given).
// stamp_of_frame maps the MOT frame index to its time (see track_spans).
void write_standard_figures(const std::filesystem::path& dir, const metrics::PoseEvaluation& pose,
                            const std::map<std::string, const metrics::MotAccumulator*>& tracking,
                            const std::vector<double>& stamp_of_frame, RunReport& r);

// Writes report.json, pose_joints.csv, tracking.csv, report.md into `dir` (created if needed).
void write_run_report(const std::filesystem::path& dir, const RunReport& r);

}  // namespace mvskel::eval::report
