#pragma once
// The report plots' data series, built from a run's pose samples.
#include <map>
#include <string>
#include <vector>

#include "mvskel/core/joints.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"
#include "mvskel/eval/report/plot.hpp"

namespace mvskel::eval::report {

// Series from pose samples. Error over time: one series per joint (in the order given), x the
// stamp, y the mean over the persons matched at that stamp (position error in mm, or the
// reprojection error in px where measurable); where a joint has no value for longer than 1.5
// output periods (the median step between the samples' stamps), a NaN point between its two
// neighbours breaks the line. Error vs distance: one series per method, x the GT
// joint's distance to the nearest camera centre (m), y the position error (mm).
std::vector<Series> error_over_time(const std::vector<metrics::PoseSample>& samples,
                                    const std::vector<core::Joint>& joints, bool reprojection = false);
std::vector<Series> error_vs_camera_distance(const std::map<std::string, std::vector<metrics::PoseSample>>& by_method);

}  // namespace mvskel::eval::report
