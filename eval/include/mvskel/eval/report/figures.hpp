#pragma once
// The report's standard figures as PNG plots.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {

// The report's standard figures, written into `dir` as PNG and appended to r.figures:
//  error_time_<method>.png  position error over time per Table I joint (one per method),
//  error_distance.png       position error vs distance to the nearest camera, all methods,
//  error_joints.png         mean ± std position error per Table I joint, one bar per method,
//  tracks_<method>.png      track ids over time coloured by GT person (where tracking is given).
// stamp_of_frame maps the MOT frame index to its time (see track_spans).
void write_standard_figures(const std::filesystem::path& dir, const metrics::PoseEvaluation& pose,
                            const std::map<std::string, const metrics::MotAccumulator*>& tracking,
                            const std::vector<double>& stamp_of_frame, RunReport& r);

}  // namespace mvskel::eval::report
