#pragma once
// The run's figures as JSON (report.json).
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {

// JSON: NaN (metric undefined, e.g. no samples) is written as null.
nlohmann::json to_json(const metrics::RunningStats& s);   // {count, mean, std, min, max}
nlohmann::json to_json(const metrics::JointSummary& s, const std::vector<double>& pck_thresholds_mm);
nlohmann::json to_json(const metrics::PoseSummary& s);    // {steps, ..., overall: {...}, joints: {head: {...}, ...}}
nlohmann::json to_json(const metrics::MotSummary& s);
nlohmann::json to_json(const RunReport& r);
// Pretty-printed (2 spaces, keys sorted as nlohmann::json keeps them), atomically.
void write_json(const std::filesystem::path& path, const nlohmann::json& j);

}  // namespace mvskel::eval::report
