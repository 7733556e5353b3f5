#include "mvskel/eval/report/report_markdown.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mvskel/eval/report/number_format.hpp"
#include "mvskel/eval/report/table_i.hpp"

namespace mvskel::eval::report {

namespace {
std::string pm(const metrics::RunningStats& s, int decimals = 1) {
  if (s.count() == 0) return "-";
  return format_fixed(s.mean(), decimals) + " ± " + format_fixed(s.stddev(), decimals);
}
// A share as a percentage; "-" when undefined (no ground truth counted).
std::string pct(double share) { return std::isnan(share) ? std::string("-") : format_fixed(100.0 * share, 1) + " %"; }

// A settings value as a table cell: numbers to 4 significant digits (a latency of
// 0.15556255534539606 s reads 0.1556), strings as they are, a list of scalars comma-separated.
std::string cell(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  if (v.is_array() && std::all_of(v.begin(), v.end(), [](const nlohmann::json& e) { return e.is_primitive(); })) {
    std::string out;
    for (const auto& e : v) out += (out.empty() ? "" : ", ") + cell(e);
    return out;
  }
  return v.dump();
}

// One row per leaf of the run's settings: nested objects flattened to dotted keys
// (fusion.tracks_created), in the objects' (sorted) key order.
void add_setting_rows(const std::string& key, const nlohmann::json& v, std::string& s) {
  if (v.is_object() && !v.empty()) {
    for (const auto& [k, child] : v.items()) add_setting_rows(key + "." + k, child, s);
    return;
  }
  s += "| " + key + " | " + cell(v) + " |\n";
}

// Per-joint table over Table I's joints: one row per method.
std::string joint_table(const std::map<std::string, metrics::PoseSummary>& pose, TableMetric metric) {
  std::vector<TableIRow> rows;
  for (const auto& [m, s] : pose) rows.push_back(table_i_row("", m, s, metric));
  TableIOptions o;
  o.cap = 1e300;  // a report shows every figure; the cap is for the paper's layout only
  o.bold_method.clear();
  std::string t = table_i_markdown(rows, o);
  // No network column here: drop the first cell of every line.
  std::string out;
  std::size_t start = 0;
  while (start < t.size()) {
    const std::size_t end = t.find('\n', start);
    const std::string line = t.substr(start, end - start);
    const std::size_t second_bar = line.find('|', 1);
    out += line.substr(second_bar) + "\n";
    start = end + 1;
  }
  return out;
}
}  // namespace

std::string markdown_report(const RunReport& r) {
  std::string s = "# " + (r.title.empty() ? std::string("Evaluation report") : r.title) + "\n\n";
  if (!r.info.empty()) {
    s += "| Setting | Value |\n|---|---|\n";
    for (const auto& [k, v] : r.info.items()) add_setting_rows(k, v, s);
    s += "\n";
  }
  if (!r.pose.empty()) {
    const std::vector<double>& th = r.pose.begin()->second.pck_thresholds_mm;
    s += "## Pose accuracy\n\nAll joints pooled; mean ± std. Reprojection error on the reference camera C0 "
         "(eq. 7, px); MPJPE and PA-MPJPE in mm; PCK and coverage over all ground-truth joints; coverage "
         "(2+ views) over the joints of people in view of two or more cameras (docs/metrics.md).\n\n"
         "| Method | Reprojection (px) | MPJPE (mm) | PA-MPJPE (mm) |";
    for (double t : th) s += " PCK@" + format_fixed(t, 0) + " mm |";
    s += " Coverage | Coverage (2+ views) | Matched GT |\n|---|---|---|---|";
    for (std::size_t k = 0; k < th.size(); ++k) s += "---|";
    s += "---|---|---|\n";
    for (const auto& [m, p] : r.pose) {
      s += "| " + m + " | " + pm(p.overall.reprojection_px) + " | " + pm(p.overall.error_mm) + " | " +
           pm(p.overall.pa_error_mm) + " |";
      for (std::size_t k = 0; k < th.size(); ++k) s += " " + pct(p.overall.pck(k)) + " |";
      s += " " + pct(p.overall.coverage()) + " | " + pct(p.in_two_views.coverage()) + " | " +
           std::to_string(p.matched_people) + " / " +
           std::to_string(p.truth_people) + " |\n";
    }
    s += "\n### Reprojection error per joint (px, C0)\n\n" + joint_table(r.pose, TableMetric::ReprojectionPx);
    s += "\n### Position error per joint (mm)\n\n" + joint_table(r.pose, TableMetric::ErrorMm) + "\n";
  }
  if (!r.tracking.empty()) {
    s += "## Tracking\n\nCLEAR MOT and identity metrics on the centroid (docs/metrics.md).\n\n"
         "| Method | MOTA | MOTP (m) | IDF1 | ID switches | Fragmentations | FP | FN | MT / PT / ML |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [m, t] : r.tracking)
      s += "| " + m + " | " + format_fixed(t.mota, 3) + " | " + format_fixed(t.motp, 3) + " | " +
           format_fixed(t.idf1, 3) + " | " + std::to_string(t.switches) + " | " + std::to_string(t.fragmentations) +
           " | " + std::to_string(t.false_positives) + " | " + std::to_string(t.misses) + " | " +
           std::to_string(t.mostly_tracked) + " / " + std::to_string(t.partially_tracked) + " / " +
           std::to_string(t.mostly_lost) + " |\n";
    s += "\n";
  }
  if (!r.figures.empty()) {
    s += "## Figures\n\n";
    for (const auto& [caption, file] : r.figures) s += "![" + caption + "](" + file + ")\n\n*" + caption + "*\n\n";
  }
  return s;
}

}  // namespace mvskel::eval::report
