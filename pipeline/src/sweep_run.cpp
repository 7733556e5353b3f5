// One sweep run: the point's scene through run_bench, its key figures as a result record.
#include "mvskel/pipeline/sweep_run.hpp"

#include <chrono>
#include <cmath>

#include "mvskel/pipeline/bench.hpp"
#include "mvskel/pipeline/sweep_point.hpp"

namespace mvskel::pipeline {
namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// PCK at 100 mm (docs/metrics.md: the thresholds are a list; find 100 rather than assume its index).
double pck100(const eval::metrics::PoseSummary& s) {
  for (std::size_t i = 0; i < s.pck_thresholds_mm.size(); ++i)
    if (s.pck_thresholds_mm[i] == 100.0) return s.overall.pck(i);
  return std::nan("");
}

}  // namespace

nlohmann::json run_sweep_point(const SweepSpec& spec, const SweepPoint& point) {
  const auto start = std::chrono::steady_clock::now();
  const sim::scene::Scene scene = load_point_scene(spec, point);
  BenchOptions options;
  options.keep_samples = false;  // the sweep reads summaries only
  const BenchResult r = run_bench(scene, options);

  nlohmann::json figures = nlohmann::json::object();
  for (const std::string m : eval::metrics::kMethods) {
    const eval::metrics::PoseAccumulator* acc = r.pose.find(m);
    const eval::metrics::PoseSummary s = acc ? acc->summary() : eval::metrics::PoseSummary{};
    const double nan = std::nan("");
    figures[m + "_mpjpe_mm"] = number_or_null(acc ? s.overall.error_mm.mean() : nan);
    figures[m + "_reproj_c0_px"] = number_or_null(acc ? s.overall.reprojection_px.mean() : nan);
    figures[m + "_pck100"] = number_or_null(acc ? pck100(s) : nan);
    figures[m + "_coverage"] = number_or_null(acc ? s.overall.coverage() : nan);
    figures[m + "_coverage_2views"] = number_or_null(acc ? s.in_two_views.coverage() : nan);
  }
  const eval::metrics::MotSummary mot = r.tracking->summary();
  figures["mota"] = number_or_null(mot.mota);
  figures["idf1"] = number_or_null(mot.idf1);
  figures["id_switches"] = mot.switches;
  figures["captures"] = r.captures;

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {{"run_id", point.run_id},
          {"index", point.index},
          {"parameters", point_parameters(spec, point)},
          {"seed", scene.seed},
          {"cameras", r.cameras_used},
          {"backend", r.backend},
          {"fingerprint", point_fingerprint(spec, point)},
          {"figures", figures},
          {"wall_s", wall_s}};
}

}  // namespace mvskel::pipeline
