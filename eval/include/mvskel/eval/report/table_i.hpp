#pragma once
// The paper's Table I as Markdown: rows network x method (1-, 2-, 4-camera x MAF_30, MAF_40,
// UKF), columns the 12 limb joints in the paper's order, cells "mean ± std" with one decimal,
// ">100" where the mean exceeds 100 (the paper prints no figure there), the proposed method's
// rows in bold (the paper's "Ours").
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mvskel/core/joints.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"

namespace mvskel::eval::report {

// Table I's columns: r-shoulder ... l-ankle (no head, neck or chest).
inline constexpr std::array<core::Joint, 12> kTableIJoints = {
    core::Joint::RShoulder, core::Joint::RElbow, core::Joint::RWrist, core::Joint::LShoulder,
    core::Joint::LElbow,    core::Joint::LWrist, core::Joint::RHip,   core::Joint::RKnee,
    core::Joint::RAnkle,    core::Joint::LHip,   core::Joint::LKnee,  core::Joint::LAnkle};
// The column heading the paper prints ("r-shoulder").
std::string table_i_heading(core::Joint j);

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
  std::int64_t count = 0;
};

struct TableIRow {
  std::string network;  // "single-camera network", "2-camera network", "4-camera network"
  std::string method;   // "MAF_30", "MAF_40", "UKF"
  std::array<std::optional<MeanStd>, 12> cells{};  // nullopt: no sample
};

enum class TableMetric { ReprojectionPx, ErrorMm };

struct TableIOptions {
  double cap = 100.0;               // means above this print as ">cap" (the paper: ">100")
  int decimals = 1;
  std::string bold_method = "UKF";  // rows printed in bold, as the paper does for its method
  std::string missing = "n/a";      // a cell without samples
};

// The row for one method of one network from its accumulated summary.
TableIRow table_i_row(const std::string& network, const std::string& method, const metrics::PoseSummary& summary,
                      TableMetric metric = TableMetric::ReprojectionPx);

// The whole table: for each network (name, its evaluation) the rows of `methods` in that order
// (methods the evaluation lacks are skipped).
struct NetworkEvaluation {
  std::string network;
  const metrics::PoseEvaluation* evaluation = nullptr;
};
std::vector<TableIRow> table_i_rows(const std::vector<NetworkEvaluation>& networks,
                                    const std::vector<std::string>& methods = {metrics::kMethodMaf30,
                                                                               metrics::kMethodMaf40,
                                                                               metrics::kMethodUkf},
                                    TableMetric metric = TableMetric::ReprojectionPx);

// "54.9 ± 58.6", ">100", or options.missing.
std::string format_table_cell(const std::optional<MeanStd>& cell, const TableIOptions& options = {});

// Markdown table: | Network | Method | r-shoulder | ... | l-ankle |; the network name printed on
// the first row of each consecutive group only (the paper's multirow), bold rows as configured.
std::string table_i_markdown(const std::vector<TableIRow>& rows, const TableIOptions& options = {});

// Relative improvement of `method` over each other method of the same network, on the means of
// the joints both have: 100 * (1 - mean_method / mean_other), reported as mean, min and max over
// the joints (the paper's text: "from 50 % to 60 %" for 1 and 2 cameras, "18 % to 32 %" for 4).
struct Improvement {
  std::string network, method, baseline;
  double mean_percent = 0.0, min_percent = 0.0, max_percent = 0.0;
  int joints = 0;
};
std::vector<Improvement> improvements(const std::vector<TableIRow>& rows, const std::string& method = "UKF");
std::string improvements_markdown(const std::vector<Improvement>& list);

}  // namespace mvskel::eval::report
