#pragma once
// One point of a sweep run end to end, and the figures its result record keeps.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/pipeline/sweep_file.hpp"

namespace mvskel::pipeline {

// Runs one point end to end (run_bench) and returns its result record: run id, parameters,
// fingerprint, the key figures (sweep_metric_names()) and wall seconds.
nlohmann::json run_sweep_point(const SweepSpec& spec, const SweepPoint& point);

}  // namespace mvskel::pipeline
