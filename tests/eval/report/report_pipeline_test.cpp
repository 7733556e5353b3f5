// A synthetic run through the whole evaluation path: per-step pose metrics for two methods,
// tracking metrics, standard figures and the report folder; twice, byte for byte the same.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mvskel/core/io/read_file.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/eval/report/figures.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::eval::report {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  return core::io::read_file(p).value_or("");
}

core::CameraRig two_cameras() {
  core::CameraRig rig;
  for (const auto& pos : {Eigen::Vector3d(-2.5, -2.5, 2.5), Eigen::Vector3d(2.5, -2.5, 2.5)}) {
    core::RigCamera c;
    c.name = "k" + std::to_string(rig.cameras.size());
    c.calib = core::kinect_v2_preset();
    c.T_world_colour = core::look_at(pos, {0, 0, 1});
    rig.cameras.push_back(c);
  }
  return rig;
}

core::PersonPose walking(double t) {
  core::PersonPose p;
  p.person_id = 1;
  const Eigen::Vector3d centre(std::cos(0.5 * t), std::sin(0.5 * t), 1.3);
  for (int j = 0; j < core::kNumJoints; ++j)
    p.p_world_m[j] = centre + Eigen::Vector3d(0.05 * (j % 4) - 0.1, 0.03 * (j % 3), 0.4 - 0.12 * j);
  return p;
}

// Writes the full report of a 3 s synthetic run into dir; returns the UKF pose summary.
metrics::PoseSummary run(const fs::path& dir) {
  metrics::PoseEvaluation pose(two_cameras(), 0);
  metrics::MotAccumulator ukf_tracks;
  core::Rng rng(2024);
  std::vector<double> stamps;
  for (int f = 0; f < 90; ++f) {
    const double t = f / 30.0;
    stamps.push_back(t);
    const std::vector<core::PersonPose> truth = {walking(t)};
    metrics::EstimatedPerson ukf, maf;
    ukf.id = f < 60 ? 3 : 4;  // one id switch at 2 s
    maf.id = 3;
    const core::PersonPose lagged = walking(t - 0.5);  // a moving average lags behind
    for (int j = 0; j < core::kNumJoints; ++j) {
      ukf.p_world_m[j] = truth[0].p_world_m[j] + Eigen::Vector3d(rng.normal(0, 0.02), rng.normal(0, 0.02), rng.normal(0, 0.02));
      ukf.valid[j] = true;
      maf.p_world_m[j] = lagged.p_world_m[j];
      maf.valid[j] = true;
    }
    pose.add(metrics::kMethodUkf, t, truth, std::vector<metrics::EstimatedPerson>{ukf});
    pose.add(metrics::kMethodMaf30, t, truth, std::vector<metrics::EstimatedPerson>{maf});
    const std::vector<int> gt_ids = {1}, track_ids = {ukf.id};
    const std::vector<Eigen::Vector3d> gt_c = {metrics::person_centroid_m(truth[0])},
                                       tr_c = {*metrics::person_centroid_m(ukf)};
    ukf_tracks.update_positions(f, gt_ids, gt_c, track_ids, tr_c, 0.5);
  }
  RunReport r;
  r.title = "synthetic run";
  r.info = {{"cameras", 2}, {"seed", 2024}};
  for (const auto& [m, acc] : pose.methods()) r.pose[m] = acc.summary();
  r.tracking[metrics::kMethodUkf] = ukf_tracks.summary();
  write_standard_figures(dir, pose, {{metrics::kMethodUkf, &ukf_tracks}}, stamps, r);
  write_run_report(dir, r);
  return r.pose[metrics::kMethodUkf];
}

TEST(ReportPipeline, WritesEveryFileAndIsDeterministic) {
  const fs::path base = fs::path(MVSKEL_BINARY_DIR) / "test-output" / "eval" / "pipeline";
  fs::remove_all(base);
  const metrics::PoseSummary ukf = run(base / "a");
  run(base / "b");
  // 3D noise of 20 mm per axis: mean error 20 * sqrt(8 / pi) = 31.9 mm (chi distribution, 3 dof).
  EXPECT_NEAR(ukf.overall.error_mm.mean(), 31.9, 2.0);
  EXPECT_DOUBLE_EQ(ukf.overall.coverage(), 1.0);
  EXPECT_GT(ukf.overall.reprojection_px.count(), 1000);
  const std::vector<std::string> files = {"report.json", "report.md", "pose_joints.csv", "tracking.csv",
                                          "error_time_UKF.png", "error_time_MAF_30.png", "error_distance.png",
                                          "error_joints.png", "tracks_UKF.png"};
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(base / "a" / f)) << f;
    EXPECT_EQ(slurp(base / "a" / f), slurp(base / "b" / f)) << f;
  }
  const auto j = nlohmann::json::parse(slurp(base / "a" / "report.json"));
  EXPECT_EQ(j["tracking"]["UKF"]["switches"], 1);
  EXPECT_GT(j["pose"]["MAF_30"]["overall"]["error_mm"]["mean"].get<double>(),
            j["pose"]["UKF"]["overall"]["error_mm"]["mean"].get<double>());
  EXPECT_EQ(j["figures"].size(), 5u);
  const std::string md = slurp(base / "a" / "report.md");
  EXPECT_NE(md.find("![UKF: track ids over time](tracks_UKF.png)"), std::string::npos);
}

}  // namespace
}  // namespace mvskel::eval::report
