#pragma once
// The run as a Markdown report (report.md).
#include <string>

#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {

// The Markdown report: summary per method (MPJPE, PA-MPJPE, PCK, coverage, reprojection error),
// per-joint reprojection error and MPJPE tables (Table I's joints), tracking metrics, figures.
std::string markdown_report(const RunReport& r);

}  // namespace mvskel::eval::report
