#pragma once
// report.html: one self-contained page of a run (docs/report.md) that opens from disk with no
// server and no network. The page's own HTML/CSS/JS (tools/report-web/report.html) is compiled
// into the program; the libraries it draws with (three.js for the 3D playback, uPlot for the
// charts) are read at writing time from the npm cache that tools/install-deps.sh fills, and
// inlined. The run's figures, chart series and playback frames go into the page as one JSON.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"
#include "mvskel/eval/report/playback.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {

// The folder holding the inlined libraries: $MVSKEL_REPORT_WEB_DIR when set, else
// ~/.cache/mvskel/npm-report/node_modules ($HOME; empty path when neither is set).
std::filesystem::path report_web_modules_dir();

// The chart series of a run, as the page reads them:
//  error_time    {method: {t: [bin centres, s], joints: {name: [mean mm | null]}}}: per joint the
//                mean error over the outputs in each kPlaybackPeriod_s bin; null where the method
//                gave that joint no position in the bin (drawn as a gap),
//  error_distance {method: {x: [m], y: [mm]}}: at most kScatterPointsPerMethod samples, evenly
//                strided so the page stays small,
//  joint_bars    {joints: [...], methods: {method: {mean: [...], std: [...]}}} (Table I joints),
//  tracks        {method: [{track, truth, begin_s, end_s}]} (track_spans of the MOT events).
inline constexpr std::size_t kScatterPointsPerMethod = 3000;
nlohmann::json chart_series(const metrics::PoseEvaluation& pose,
                            const std::map<std::string, const metrics::MotAccumulator*>& tracking,
                            const std::vector<double>& stamp_of_frame);

// The whole page with `data` ({report, charts, playback, joints}) and the libraries from
// `modules_dir` inlined. Throws std::runtime_error naming the first library file it cannot read.
std::string report_html(const nlohmann::json& data, const std::filesystem::path& modules_dir);

// Writes dir/report.html (atomically) from the run report, chart series and playback. Returns
// nullopt on success; when the library cache is missing, writes nothing and returns one line
// saying which folder is missing and how to fill it (the Markdown/CSV report stands alone).
std::optional<std::string> write_report_html(const std::filesystem::path& dir, const RunReport& r,
                                             const nlohmann::json& charts, const Playback& playback);

}  // namespace mvskel::eval::report
