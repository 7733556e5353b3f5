#pragma once
// The run's tables as CSV (pose_joints.csv, tracking.csv, samples.csv).
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"

namespace mvskel::eval::report {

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

}  // namespace mvskel::eval::report
