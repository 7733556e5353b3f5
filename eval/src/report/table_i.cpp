// Table I formatting (table.hpp). The conventions follow the paper's LaTeX source: one decimal,
// "$\pm$" between mean and std, "\textgreater100" for means above 100, bold "Ours" rows.
#include "mvskel/eval/report/table_i.hpp"

#include <algorithm>
#include <cmath>

#include "mvskel/eval/report/number_format.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {

std::string table_i_heading(core::Joint j) {
  std::string s(core::joint_name(j));
  std::replace(s.begin(), s.end(), '_', '-');
  return s;
}

TableIRow table_i_row(const std::string& network, const std::string& method, const metrics::PoseSummary& summary,
                      TableMetric metric) {
  TableIRow row{network, method, {}};
  for (std::size_t c = 0; c < kTableIJoints.size(); ++c) {
    const metrics::JointSummary& js = summary.joints[core::index(kTableIJoints[c])];
    const metrics::RunningStats& st = metric == TableMetric::ReprojectionPx ? js.reprojection_px : js.error_mm;
    if (st.count() > 0) row.cells[c] = MeanStd{st.mean(), st.stddev(), st.count()};
  }
  return row;
}

std::vector<TableIRow> table_i_rows(const std::vector<NetworkEvaluation>& networks,
                                    const std::vector<std::string>& methods, TableMetric metric) {
  std::vector<TableIRow> rows;
  for (const NetworkEvaluation& n : networks) {
    if (!n.evaluation) continue;
    for (const std::string& m : methods)
      if (const metrics::PoseAccumulator* acc = n.evaluation->find(m))
        rows.push_back(table_i_row(n.network, m, acc->summary(), metric));
  }
  return rows;
}

std::string format_table_cell(const std::optional<MeanStd>& cell, const TableIOptions& o) {
  if (!cell) return o.missing;
  // The unrounded mean decides: 100.04 prints ">100", not "100.0 ± ...".
  if (cell->mean > o.cap) return ">" + format_fixed(o.cap, 0);
  return format_fixed(cell->mean, o.decimals) + " ± " + format_fixed(cell->std, o.decimals);
}

std::string table_i_markdown(const std::vector<TableIRow>& rows, const TableIOptions& o) {
  std::string s = "| Network | Method |";
  for (core::Joint j : kTableIJoints) s += " " + table_i_heading(j) + " |";
  s += "\n|---|---|";
  for (std::size_t c = 0; c < kTableIJoints.size(); ++c) s += "---|";
  s += "\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const TableIRow& row = rows[r];
    const bool first_of_group = r == 0 || rows[r - 1].network != row.network;
    const bool bold = row.method == o.bold_method;
    auto b = [&](const std::string& x) { return bold ? "**" + x + "**" : x; };
    s += "| " + (first_of_group ? row.network : std::string()) + " | " + b(row.method) + " |";
    for (const auto& cell : row.cells) s += " " + b(format_table_cell(cell, o)) + " |";
    s += "\n";
  }
  return s;
}

std::vector<Improvement> improvements(const std::vector<TableIRow>& rows, const std::string& method) {
  std::vector<Improvement> out;
  for (const TableIRow& ours : rows) {
    if (ours.method != method) continue;
    for (const TableIRow& other : rows) {
      if (other.network != ours.network || other.method == method) continue;
      Improvement imp{ours.network, method, other.method, 0, 0, 0, 0};
      double sum = 0, lo = INFINITY, hi = -INFINITY;
      for (std::size_t c = 0; c < ours.cells.size(); ++c) {
        if (!ours.cells[c] || !other.cells[c] || !(other.cells[c]->mean > 0)) continue;
        const double p = 100.0 * (1.0 - ours.cells[c]->mean / other.cells[c]->mean);
        sum += p;
        lo = std::min(lo, p);
        hi = std::max(hi, p);
        ++imp.joints;
      }
      if (imp.joints == 0) continue;
      imp.mean_percent = sum / imp.joints;
      imp.min_percent = lo;
      imp.max_percent = hi;
      out.push_back(imp);
    }
  }
  return out;
}

std::string improvements_markdown(const std::vector<Improvement>& list) {
  std::string s = "| Network | Method | Baseline | Mean improvement | Min | Max | Joints |\n|---|---|---|---|---|---|---|\n";
  for (const Improvement& i : list)
    s += "| " + i.network + " | " + i.method + " | " + i.baseline + " | " + format_fixed(i.mean_percent, 1) +
         " % | " + format_fixed(i.min_percent, 1) + " % | " + format_fixed(i.max_percent, 1) + " % | " +
         std::to_string(i.joints) + " |\n";
  return s;
}

}  // namespace mvskel::eval::report
