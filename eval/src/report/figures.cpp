#include "mvskel/eval/report/figures.hpp"

#include <cctype>

#include "mvskel/eval/report/plot.hpp"
#include "mvskel/eval/report/plot_series.hpp"
#include "mvskel/eval/report/table_i.hpp"

namespace mvskel::eval::report {

namespace {
// File names keep letters, digits, '-' and '_' only.
std::string file_safe(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}
}  // namespace

void write_standard_figures(const std::filesystem::path& dir, const metrics::PoseEvaluation& pose,
                            const std::map<std::string, const metrics::MotAccumulator*>& tracking,
                            const std::vector<double>& stamp_of_frame, RunReport& r) {
  std::filesystem::create_directories(dir);
  const std::vector<core::Joint> joints(kTableIJoints.begin(), kTableIJoints.end());
  std::map<std::string, std::vector<metrics::PoseSample>> samples;
  for (const auto& [method, acc] : pose.methods()) {
    samples[method] = acc.samples();
    PlotStyle style;
    style.title = method + ": position error over time";
    style.x_label = "time (s)";
    style.y_label = "error (mm)";
    style.y_min = 0.0;  // an error is never negative
    const std::string file = "error_time_" + file_safe(method) + ".png";
    write_line_plot(dir / file, error_over_time(acc.samples(), joints), style);
    r.figures.emplace_back(style.title, file);
  }
  if (!samples.empty()) {
    PlotStyle style;
    style.title = "Position error vs distance to the nearest camera";
    style.x_label = "distance (m)";
    style.y_label = "error (mm)";
    style.y_min = 0.0;
    write_scatter_plot(dir / "error_distance.png", error_vs_camera_distance(samples), style);
    r.figures.emplace_back(style.title, "error_distance.png");

    std::vector<std::string> categories;
    for (core::Joint j : joints) categories.push_back(table_i_heading(j));
    std::vector<BarSeries> bars;
    for (const auto& [method, acc] : pose.methods()) {
      BarSeries b{method, {}, {}};
      for (core::Joint j : joints) {
        const metrics::RunningStats& st = acc.summary().joints[core::index(j)].error_mm;
        b.values.push_back(st.mean());
        b.errors.push_back(st.stddev());
      }
      bars.push_back(std::move(b));
    }
    style.title = "Position error per joint (mean ± one std)";
    style.x_label.clear();
    write_bar_chart(dir / "error_joints.png", categories, bars, style);
    r.figures.emplace_back(style.title, "error_joints.png");
  }
  for (const auto& [method, acc] : tracking) {
    if (!acc) continue;
    PlotStyle style;
    style.title = method + ": track ids over time";
    style.x_label = "time (s)";
    const std::string file = "tracks_" + file_safe(method) + ".png";
    write_track_timeline(dir / file, track_spans(acc->events(), stamp_of_frame), style);
    r.figures.emplace_back(style.title, file);
  }
}

}  // namespace mvskel::eval::report
