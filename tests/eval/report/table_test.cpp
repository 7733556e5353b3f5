// Table I formatting, checked against the paper's printed conventions (paper.tex, Table I).
#include <gtest/gtest.h>

#include "mvskel/eval/report/table_i.hpp"

namespace mvskel::eval::report {
namespace {

TableIRow row(const std::string& net, const std::string& method, double mean, double std) {
  TableIRow r{net, method, {}};
  for (auto& c : r.cells) c = MeanStd{mean, std, 10};
  return r;
}

TEST(TableI, ColumnsAreThePapersTwelveJointsInOrder) {
  std::string headings;
  for (core::Joint j : kTableIJoints) headings += table_i_heading(j) + " ";
  EXPECT_EQ(headings,
            "r-shoulder r-elbow r-wrist l-shoulder l-elbow l-wrist r-hip r-knee r-ankle l-hip l-knee l-ankle ");
}

TEST(TableI, CellsAsThePaperPrintsThem) {
  EXPECT_EQ(format_table_cell(MeanStd{54.94, 58.61, 3}), "54.9 ± 58.6");
  EXPECT_EQ(format_table_cell(MeanStd{99.2, 40.4, 3}), "99.2 ± 40.4");    // below the cap: printed
  EXPECT_EQ(format_table_cell(MeanStd{100.0, 40.4, 3}), "100.0 ± 40.4");  // the cap itself: printed
  EXPECT_EQ(format_table_cell(MeanStd{100.04, 40.4, 3}), ">100");         // unrounded mean decides
  EXPECT_EQ(format_table_cell(MeanStd{250.0, 80.0, 3}), ">100");
  EXPECT_EQ(format_table_cell(std::nullopt), "n/a");
  TableIOptions o;
  o.decimals = 2;
  o.cap = 50;
  EXPECT_EQ(format_table_cell(MeanStd{20.123, 1.0, 1}, o), "20.12 ± 1.00");
  EXPECT_EQ(format_table_cell(MeanStd{51, 1.0, 1}, o), ">50");
}

TEST(TableI, MarkdownLayoutGroupsNetworksAndBoldsTheProposedMethod) {
  const std::vector<TableIRow> rows = {row("single-camera network", "MAF_30", 120, 30),
                                       row("single-camera network", "MAF_40", 130, 30),
                                       row("single-camera network", "UKF", 54.9, 58.6),
                                       row("2-camera network", "MAF_30", 62.0, 33.0)};
  const std::string md = table_i_markdown(rows);
  const std::string header =
      "| Network | Method | r-shoulder | r-elbow | r-wrist | l-shoulder | l-elbow | l-wrist | r-hip | r-knee | "
      "r-ankle | l-hip | l-knee | l-ankle |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  ASSERT_EQ(md.substr(0, header.size()), header);
  std::string expected = header;
  expected += "| single-camera network | MAF_30 |";
  for (int i = 0; i < 12; ++i) expected += " >100 |";
  expected += "\n|  | MAF_40 |";
  for (int i = 0; i < 12; ++i) expected += " >100 |";
  expected += "\n|  | **UKF** |";
  for (int i = 0; i < 12; ++i) expected += " **54.9 ± 58.6** |";
  expected += "\n| 2-camera network | MAF_30 |";
  for (int i = 0; i < 12; ++i) expected += " 62.0 ± 33.0 |";
  expected += "\n";
  EXPECT_EQ(md, expected);
}

TEST(TableI, RowFromSummaryPicksTheMetric) {
  metrics::PoseSummary s;
  s.joints[core::index(core::Joint::RElbow)].reprojection_px.add(10);
  s.joints[core::index(core::Joint::RElbow)].reprojection_px.add(20);
  s.joints[core::index(core::Joint::RElbow)].error_mm.add(40);
  s.joints[core::index(core::Joint::Head)].reprojection_px.add(99);  // not a Table I column
  const TableIRow r = table_i_row("4-camera network", "UKF", s);
  ASSERT_TRUE(r.cells[1]);
  EXPECT_DOUBLE_EQ(r.cells[1]->mean, 15.0);
  EXPECT_DOUBLE_EQ(r.cells[1]->std, 5.0);
  EXPECT_FALSE(r.cells[0]);
  const TableIRow mm = table_i_row("4-camera network", "UKF", s, TableMetric::ErrorMm);
  EXPECT_DOUBLE_EQ(mm.cells[1]->mean, 40.0);
}

TEST(TableI, ImprovementOverEachBaselinePerNetwork) {
  std::vector<TableIRow> rows = {row("4-camera network", "MAF_30", 40, 1), row("4-camera network", "UKF", 30, 1),
                                 row("1-camera network", "UKF", 10, 1)};
  rows[0].cells[0]->mean = 60;  // one joint improves by 50 %, the rest by 25 %
  const auto list = improvements(rows);
  ASSERT_EQ(list.size(), 1u);  // the 1-camera network has no baseline
  EXPECT_EQ(list[0].baseline, "MAF_30");
  EXPECT_EQ(list[0].joints, 12);
  EXPECT_NEAR(list[0].max_percent, 50.0, 1e-12);
  EXPECT_NEAR(list[0].min_percent, 25.0, 1e-12);
  EXPECT_NEAR(list[0].mean_percent, (50.0 + 11 * 25.0) / 12, 1e-12);
  EXPECT_NE(improvements_markdown(list).find("| 4-camera network | UKF | MAF_30 | 27.1 % | 25.0 % | 50.0 % | 12 |"),
            std::string::npos);
}

}  // namespace
}  // namespace mvskel::eval::report

namespace mvskel::eval::report {
namespace {

TEST(TableI, RowsForEveryNetworkInThePapersMethodOrder) {
  metrics::PoseEvaluation one, four;
  core::PersonPose truth;
  truth.person_id = 1;
  for (int j = 0; j < core::kNumJoints; ++j)
    truth.p_world_m[j] = Eigen::Vector3d(0.1 * j, 0.05 * (j % 3), 1.0 + 0.02 * j);
  auto shifted = [&](double dx) {
    metrics::EstimatedPerson e;
    e.id = 1;
    for (int j = 0; j < core::kNumJoints; ++j) {
      e.p_world_m[j] = truth.p_world_m[j] + Eigen::Vector3d(dx, 0, 0);
      e.valid[j] = true;
    }
    return std::vector<metrics::EstimatedPerson>{e};
  };
  const std::vector<core::PersonPose> gt = {truth};
  one.add(metrics::kMethodUkf, 0, gt, shifted(0.05));
  one.add(metrics::kMethodMaf30, 0, gt, shifted(0.2));
  four.add(metrics::kMethodMaf40, 0, gt, shifted(0.1));
  four.add(metrics::kMethodUkf, 0, gt, shifted(0.02));
  const auto rows =
      table_i_rows({{"single-camera network", &one}, {"4-camera network", &four}},
                   {metrics::kMethodMaf30, metrics::kMethodMaf40, metrics::kMethodUkf}, TableMetric::ErrorMm);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].method, "MAF_30");
  EXPECT_EQ(rows[1].method, "UKF");
  EXPECT_EQ(rows[2].network, "4-camera network");
  EXPECT_EQ(rows[2].method, "MAF_40");
  EXPECT_NEAR(rows[3].cells[0]->mean, 20.0, 1e-9);
  const std::string md = table_i_markdown(rows);
  EXPECT_NE(md.find("| single-camera network | MAF_30 | >100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("|  | **UKF** | **50.0 ± 0.0** |"), std::string::npos) << md;
}

}  // namespace
}  // namespace mvskel::eval::report
