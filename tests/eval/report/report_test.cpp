// Report writers: JSON figures, CSV layout, Markdown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/eval/report/number_format.hpp"
#include "mvskel/eval/report/report_csv.hpp"
#include "mvskel/eval/report/report_json.hpp"
#include "mvskel/eval/report/report_markdown.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(MVSKEL_BINARY_DIR) / "test-output" / "eval" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  return core::io::read_file(p).value_or("");
}

std::vector<std::string> names_in(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

RunReport sample_report() {
  RunReport r;
  r.title = "unit";
  r.info = {{"scene", "tiny.yaml"}, {"cameras", 4}};
  metrics::PoseSummary p;
  p.pck_thresholds_mm = {50, 100};
  for (auto& j : p.joints) j.within_threshold = {0, 0};
  p.overall.within_threshold = {3, 4};
  p.overall.truth_count = 5;
  p.overall.covered_count = 4;
  p.in_two_views.truth_count = 4;
  p.in_two_views.covered_count = 3;
  p.overall.error_mm.add(10);
  p.overall.error_mm.add(30);
  p.joints[core::index(core::Joint::RElbow)].reprojection_px.add(12.5);
  p.steps = 1;
  r.pose["UKF"] = p;
  metrics::MotAccumulator acc;
  const std::vector<int> ids = {1};
  acc.update(0, ids, ids, Eigen::MatrixXd::Constant(1, 1, 0.25));
  r.tracking["UKF"] = acc.summary();
  r.figures = {{"Error over time", "error_time.png"}};
  return r;
}

TEST(Report, JsonHoldsEveryFigureAndNullForUndefined) {
  const nlohmann::json j = to_json(sample_report());
  EXPECT_EQ(j["title"], "unit");
  EXPECT_EQ(j["info"]["cameras"], 4);
  const auto& ukf = j["pose"]["UKF"];
  EXPECT_DOUBLE_EQ(ukf["overall"]["error_mm"]["mean"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(ukf["overall"]["error_mm"]["std"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(ukf["overall"]["pck_50mm"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(ukf["overall"]["coverage"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(ukf["in_two_views"]["coverage"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(ukf["joints"]["r_elbow"]["reprojection_px"]["mean"].get<double>(), 12.5);
  EXPECT_TRUE(ukf["joints"]["head"]["error_mm"]["mean"].is_null());
  EXPECT_TRUE(ukf["joints"]["head"]["coverage"].is_null());
  const auto& t = j["tracking"]["UKF"];
  EXPECT_DOUBLE_EQ(t["mota"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(t["motp_m"].get<double>(), 0.25);
  EXPECT_EQ(t["id_assignment"][0]["track_id"], 1);
  EXPECT_EQ(j["figures"][0]["file"], "error_time.png");
}

TEST(Report, CsvTablesHaveHeaderAndOneRowPerJointAndMethod) {
  const RunReport r = sample_report();
  const std::string csv = pose_joints_csv(r.pose);
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header,
            "method,joint,truth,covered,coverage,reprojection_mean_px,reprojection_std_px,error_mean_mm,error_std_mm,"
            "pa_error_mean_mm,pa_error_std_mm,pck_50mm,pck_100mm");
  int rows = 0;
  std::string last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, core::kNumJoints + 1);
  EXPECT_EQ(last, "UKF,all,5,4,0.8,,,20,10,,,0.6,0.8");
  const std::string t = tracking_csv(r.tracking);
  EXPECT_NE(t.find("\nUKF,1,1,1,1,0,0,0,"), std::string::npos);
  EXPECT_EQ(csv_escape("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_escape("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(format_fixed(-0.04, 1), "0.0");
  EXPECT_EQ(format_fixed(std::nan(""), 1), "-");
}

TEST(Report, MarkdownSettingsTableFlattensNestedObjectsToDottedKeys) {
  RunReport r;
  r.info = {{"fusion", {{"tracks_created", 2}, {"latency", {{"mean_s", 0.15556255534539606}}}}},
            {"windows", {30, 40}},
            {"empty", nlohmann::json::object()}};
  const std::string md = markdown_report(r);
  EXPECT_NE(md.find("| fusion.latency.mean_s | 0.1556 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| fusion.tracks_created | 2 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| windows | 30, 40 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| empty | {} |\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("{\""), std::string::npos) << "no JSON left in a cell:\n" << md;
}

TEST(Report, MarkdownAndFolderWriter) {
  const RunReport r = sample_report();
  const std::string md = markdown_report(r);
  EXPECT_EQ(md.rfind("# unit\n", 0), 0u);
  EXPECT_NE(md.find("| UKF | - | 20.0 ± 10.0 | - | 60.0 % | 80.0 % | 80.0 % | 75.0 % | 0 / 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Method | r-shoulder |"), std::string::npos);
  EXPECT_NE(md.find("| UKF | n/a | 12.5 ± 0.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| UKF | 1.000 | 0.250 | 1.000 | 0 | 0 | 0 | 0 | 1 / 0 / 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("![Error over time](error_time.png)"), std::string::npos);
  EXPECT_NE(md.find("| cameras | 4 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| scene | tiny.yaml |\n"), std::string::npos) << md;
  const fs::path d = fresh_dir("run_report") / "out";
  write_run_report(d, r);
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"pose_joints.csv", "report.json", "report.md", "tracking.csv"}));
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "report.json")), to_json(r));
  EXPECT_EQ(slurp(d / "report.md"), md);
}

}  // namespace
}  // namespace mvskel::eval::report
