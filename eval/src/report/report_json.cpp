// Undefined values (NaN) become null.
#include "mvskel/eval/report/report_json.hpp"

#include <cmath>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/eval/report/number_format.hpp"

namespace mvskel::eval::report {

namespace {
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

std::string pck_key(double t) { return "pck_" + format_fixed(t, 0) + "mm"; }
}  // namespace

nlohmann::json to_json(const metrics::RunningStats& s) {
  return {{"count", s.count()}, {"mean", num(s.mean())}, {"std", num(s.stddev())},
          {"min", num(s.min())}, {"max", num(s.max())}};
}

nlohmann::json to_json(const metrics::JointSummary& s, const std::vector<double>& thresholds) {
  nlohmann::json j = {{"truth", s.truth_count},
                      {"covered", s.covered_count},
                      {"coverage", num(s.coverage())},
                      {"reprojection_px", to_json(s.reprojection_px)},
                      {"error_mm", to_json(s.error_mm)},
                      {"pa_error_mm", to_json(s.pa_error_mm)}};
  for (std::size_t k = 0; k < thresholds.size(); ++k) j[pck_key(thresholds[k])] = num(s.pck(k));
  return j;
}

nlohmann::json to_json(const metrics::PoseSummary& s) {
  nlohmann::json joints = nlohmann::json::object();
  for (int j = 0; j < core::kNumJoints; ++j)
    joints[std::string(core::joint_name(static_cast<core::Joint>(j)))] = to_json(s.joints[j], s.pck_thresholds_mm);
  return {{"steps", s.steps},
          {"truth_people", s.truth_people},
          {"matched_people", s.matched_people},
          {"unmatched_estimates", s.unmatched_estimates},
          {"pck_thresholds_mm", s.pck_thresholds_mm},
          {"mpjpe_mm", to_json(s.mpjpe_mm)},
          {"pa_mpjpe_mm", to_json(s.pa_mpjpe_mm)},
          {"overall", to_json(s.overall, s.pck_thresholds_mm)},
          {"in_two_views", to_json(s.in_two_views, s.pck_thresholds_mm)},
          {"joints", joints}};
}

nlohmann::json to_json(const metrics::MotSummary& s) {
  nlohmann::json assignment = nlohmann::json::array();
  for (const auto& [gt, track] : s.id_assignment) assignment.push_back({{"truth_id", gt}, {"track_id", track}});
  return {{"frames", s.frames},
          {"truth_count", s.truth_count},
          {"track_count", s.track_count},
          {"matches", s.matches},
          {"switches", s.switches},
          {"misses", s.misses},
          {"false_positives", s.false_positives},
          {"transfers", s.transfers},
          {"ascends", s.ascends},
          {"migrates", s.migrates},
          {"fragmentations", s.fragmentations},
          {"unique_truth", s.unique_truth},
          {"unique_tracks", s.unique_tracks},
          {"mostly_tracked", s.mostly_tracked},
          {"partially_tracked", s.partially_tracked},
          {"mostly_lost", s.mostly_lost},
          {"mota", num(s.mota)},
          {"motp_m", num(s.motp)},
          {"idtp", s.idtp},
          {"idfp", s.idfp},
          {"idfn", s.idfn},
          {"idf1", num(s.idf1)},
          {"idp", num(s.idp)},
          {"idr", num(s.idr)},
          {"precision", num(s.precision)},
          {"recall", num(s.recall)},
          {"id_assignment", assignment}};
}

nlohmann::json to_json(const RunReport& r) {
  nlohmann::json pose = nlohmann::json::object(), tracking = nlohmann::json::object();
  for (const auto& [m, s] : r.pose) pose[m] = to_json(s);
  for (const auto& [m, s] : r.tracking) tracking[m] = to_json(s);
  nlohmann::json figures = nlohmann::json::array();
  for (const auto& [caption, file] : r.figures) figures.push_back({{"caption", caption}, {"file", file}});
  return {{"title", r.title}, {"info", r.info}, {"pose", pose}, {"tracking", tracking}, {"figures", figures}};
}

void write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  core::io::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace mvskel::eval::report
