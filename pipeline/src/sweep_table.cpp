// results.csv, wall_times.csv and the PNG plots of a sweep, from its result records.
#include "mvskel/pipeline/sweep_table.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "mvskel/eval/report/plot.hpp"
#include "mvskel/eval/report/report_csv.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::pipeline {
namespace {

// Numbers as docs/metrics.md's CSVs print them: 6 significant digits, '.' decimal point, integers
// as integers, an empty cell when undefined.
std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return eval::report::csv_escape(v.get<std::string>());
  return eval::report::csv_escape(v.dump());
}

std::string value_label(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << v;
  return out.c_str();
}

double as_double(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

// x positions of an axis' values: the numbers themselves when all are numbers, else 1, 2, 3...
std::vector<double> x_positions(const SweepAxis& axis, bool& numeric) {
  std::vector<double> x;
  numeric = true;
  for (const YAML::Node& v : axis.values) {
    double d = 0;
    if (!v.IsScalar() || v.Tag() == "!" || !YAML::convert<double>::decode(v, d)) numeric = false;
    x.push_back(d);
  }
  if (!numeric)
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i + 1);
  return x;
}

std::string file_safe(const std::string& name) {
  std::string s;
  for (const char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return s;
}

}  // namespace

std::string sweep_results_csv(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                              const std::vector<nlohmann::json>& results) {
  std::string out = "run,run_id,seed";
  // Appended piecewise: GCC 12 warns falsely on `"," + std::string` at -O3 (its bug 105329).
  const auto field = [&out](const std::string& v) {
    out += ',';
    out += v;
  };
  for (const SweepAxis& a : spec.axes) field(eval::report::csv_escape(a.name));
  for (const std::string& m : sweep_metric_names()) field(m);
  out += "\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json& r = results.at(i);
    if (r.is_null()) continue;
    out += std::to_string(points[i].index);
    field(points[i].run_id);
    field(cell(r.at("seed")));
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
      field(eval::report::csv_escape(value_label(spec.axes[a].values[points[i].value_index[a]])));
    const nlohmann::json& f = r.at("figures");
    for (const std::string& m : sweep_metric_names()) field(cell(f.contains(m) ? f.at(m) : nlohmann::json()));
    out += "\n";
  }
  return out;
}

std::string sweep_wall_times_csv(const std::vector<SweepPoint>& points, const std::vector<nlohmann::json>& results) {
  std::string out = "run,run_id,wall_s\n";
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!results.at(i).is_null())
      out += std::to_string(points[i].index) + "," + points[i].run_id + "," + cell(results[i].at("wall_s")) + "\n";
  return out;
}

std::vector<std::filesystem::path> write_sweep_plots(const std::filesystem::path& dir, const SweepSpec& spec,
                                                     const std::vector<SweepPoint>& points,
                                                     const std::vector<nlohmann::json>& results) {
  std::vector<std::filesystem::path> written;
  for (const std::string& metric : spec.plot_metrics) {
    for (std::size_t xa = 0; xa < spec.axes.size(); ++xa) {
      const SweepAxis& x_axis = spec.axes[xa];
      if (x_axis.values.size() < 2) continue;  // a single x value is no line
      // Lines: the first other axis with more than one value (none: one line).
      std::optional<std::size_t> la;
      for (std::size_t a = 0; a < spec.axes.size() && !la; ++a)
        if (a != xa && spec.axes[a].values.size() > 1) la = a;
      bool numeric = true;
      const std::vector<double> xs = x_positions(x_axis, numeric);
      const std::size_t n_lines = la ? spec.axes[*la].values.size() : 1;
      // Mean of the metric per (line value, x value) over seeds and the remaining axes.
      std::vector<std::vector<double>> sum(n_lines, std::vector<double>(xs.size(), 0.0));
      std::vector<std::vector<int>> count(n_lines, std::vector<int>(xs.size(), 0));
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (results[i].is_null()) continue;
        const double y = as_double(results[i].at("figures").value(metric, nlohmann::json()));
        if (!std::isfinite(y)) continue;
        const std::size_t line = la ? points[i].value_index[*la] : 0;
        sum[line][points[i].value_index[xa]] += y;
        ++count[line][points[i].value_index[xa]];
      }
      std::vector<eval::report::Series> series;
      for (std::size_t l = 0; l < n_lines; ++l) {
        eval::report::Series s;
        s.label = la ? spec.axes[*la].name + " = " + value_label(spec.axes[*la].values[l]) : metric;
        s.x = xs;
        for (std::size_t k = 0; k < xs.size(); ++k)
          s.y.push_back(count[l][k] ? sum[l][k] / count[l][k] : std::nan(""));
        series.push_back(std::move(s));
      }
      eval::report::PlotStyle style;
      style.title = metric + " vs " + x_axis.name +
                    (points.size() > xs.size() * n_lines
                         ? (spec.seeds.size() > 1 ? " (mean over seeds and other axes)" : " (mean over the other axes)")
                         : "");
      style.x_label = x_axis.name;
      if (!numeric) {
        style.x_label += " (";
        for (std::size_t k = 0; k < x_axis.values.size(); ++k)
          style.x_label += (k ? ", " : "") + std::to_string(k + 1) + " = " + value_label(x_axis.values[k]);
        style.x_label += ")";
      }
      style.y_label = metric;
      const std::filesystem::path file = dir / ("plot_" + file_safe(metric) + "_vs_" + file_safe(x_axis.name) + ".png");
      eval::report::write_line_plot(file, series, style);
      written.push_back(file);
    }
  }
  return written;
}

}  // namespace mvskel::pipeline
