#include "mvskel/eval/report/number_format.hpp"
#include "mvskel/eval/report/report_csv.hpp"

#include <cmath>
#include <cstdio>

namespace mvskel::eval::report {

namespace {
// 6 significant digits; empty cell when undefined.
std::string g6(double x) {
  if (!std::isfinite(x)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}
std::string i64(std::int64_t x) { return std::to_string(x); }

void joint_row(std::string& s, const std::string& method, std::string_view joint, const metrics::JointSummary& js,
               std::size_t thresholds) {
  s += csv_escape(method) + "," + std::string(joint) + "," + i64(js.truth_count) + "," + i64(js.covered_count) + "," +
       g6(js.coverage()) + "," + g6(js.reprojection_px.mean()) + "," + g6(js.reprojection_px.stddev()) + "," +
       g6(js.error_mm.mean()) + "," + g6(js.error_mm.stddev()) + "," + g6(js.pa_error_mm.mean()) + "," +
       g6(js.pa_error_mm.stddev());
  for (std::size_t k = 0; k < thresholds; ++k) s += "," + g6(js.pck(k));
  s += "\n";
}
}  // namespace

std::string csv_escape(std::string_view f) {
  if (f.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(f);
  std::string s = "\"";
  for (char c : f) {
    if (c == '"') s += '"';
    s += c;
  }
  return s + "\"";
}

std::string pose_joints_csv(const std::map<std::string, metrics::PoseSummary>& by_method) {
  std::vector<double> thresholds;
  if (!by_method.empty()) thresholds = by_method.begin()->second.pck_thresholds_mm;
  std::string s =
      "method,joint,truth,covered,coverage,reprojection_mean_px,reprojection_std_px,error_mean_mm,error_std_mm,"
      "pa_error_mean_mm,pa_error_std_mm";
  for (double t : thresholds) s += ",pck_" + format_fixed(t, 0) + "mm";
  s += "\n";
  for (const auto& [method, summary] : by_method) {
    if (summary.pck_thresholds_mm != thresholds)
      throw core::InputError("pose_joints_csv: method " + method + " uses other PCK thresholds than the others");
    for (int j = 0; j < core::kNumJoints; ++j)
      joint_row(s, method, core::joint_name(static_cast<core::Joint>(j)), summary.joints[j], thresholds.size());
    joint_row(s, method, "all", summary.overall, thresholds.size());
  }
  return s;
}

std::string tracking_csv(const std::map<std::string, metrics::MotSummary>& by_method) {
  std::string s =
      "method,frames,truth_count,track_count,matches,switches,misses,false_positives,transfers,ascends,migrates,"
      "fragmentations,unique_truth,unique_tracks,mostly_tracked,partially_tracked,mostly_lost,mota,motp_m,idtp,"
      "idfp,idfn,idf1,idp,idr,precision,recall\n";
  for (const auto& [m, t] : by_method) {
    s += csv_escape(m);
    for (std::int64_t v : {t.frames, t.truth_count, t.track_count, t.matches, t.switches, t.misses, t.false_positives,
                           t.transfers, t.ascends, t.migrates, t.fragmentations, std::int64_t{t.unique_truth},
                           std::int64_t{t.unique_tracks}, std::int64_t{t.mostly_tracked},
                           std::int64_t{t.partially_tracked}, std::int64_t{t.mostly_lost}})
      s += "," + i64(v);
    s += "," + g6(t.mota) + "," + g6(t.motp) + "," + i64(t.idtp) + "," + i64(t.idfp) + "," + i64(t.idfn) + "," +
         g6(t.idf1) + "," + g6(t.idp) + "," + g6(t.idr) + "," + g6(t.precision) + "," + g6(t.recall) + "\n";
  }
  return s;
}

std::string samples_csv(const std::map<std::string, std::vector<metrics::PoseSample>>& by_method) {
  std::string s = "method,stamp_s,truth_id,estimate_id,joint,error_mm,reprojection_px,nearest_camera_m\n";
  for (const auto& [m, samples] : by_method)
    for (const metrics::PoseSample& p : samples)
      s += csv_escape(m) + "," + format_fixed(p.stamp_s, 6, "") + "," + std::to_string(p.truth_id) + "," +
           std::to_string(p.estimate_id) + "," + std::string(core::joint_name(p.joint)) + "," + g6(p.error_mm) + "," +
           g6(p.reprojection_px) + "," + g6(p.nearest_camera_m) + "\n";
  return s;
}

}  // namespace mvskel::eval::report
