#pragma once
// A sweep's results as tables and plots.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/pipeline/sweep_file.hpp"

namespace mvskel::pipeline {

// results.csv: one row per finished run in grid order (`results[i]` null: not finished, no row);
// columns run, run_id, seed, the axes, the figures. No wall-clock column: the file is a pure
// function of the results (wall times go to wall_times.csv).
std::string sweep_results_csv(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                              const std::vector<nlohmann::json>& results);
std::string sweep_wall_times_csv(const std::vector<SweepPoint>& points, const std::vector<nlohmann::json>& results);

// PNG plots into `dir`: each plot metric against each axis, one line per value of another axis
// (the first other axis in file order), y the mean over seeds and the remaining axes. Returns the
// files written.
std::vector<std::filesystem::path> write_sweep_plots(const std::filesystem::path& dir, const SweepSpec& spec,
                                                     const std::vector<SweepPoint>& points,
                                                     const std::vector<nlohmann::json>& results);

}  // namespace mvskel::pipeline
