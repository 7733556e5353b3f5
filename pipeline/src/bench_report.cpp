#include "mvskel/pipeline/bench_report.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/eval/report/figures.hpp"
#include "mvskel/eval/report/number_format.hpp"
#include "mvskel/eval/report/report_csv.hpp"
#include "mvskel/eval/report/report_html.hpp"
#include "mvskel/eval/report/report_json.hpp"
#include "mvskel/eval/report/run_report.hpp"

namespace mvskel::pipeline {
namespace {

nlohmann::json stats_json(const eval::metrics::RunningStats& s) { return eval::report::to_json(s); }

std::string fixed(double v, int decimals = 1) { return eval::report::format_fixed(v, decimals); }

std::string renderer_processes_text(int processes) {
  return processes > 0 ? ", in " + std::to_string(processes) + " renderer process(es)" : "";
}

}  // namespace

BenchReportFiles write_bench_report(const std::filesystem::path& dir, const BenchResult& r) {
  eval::report::RunReport report;
  report.title = "mvskel bench: " + r.scene_name;
  for (const auto& [method, acc] : r.pose.methods()) report.pose[method] = acc.summary();
  const eval::metrics::MotSummary mot = r.tracking->summary();
  // The baselines ride on the UKF's associations, so their tracking figures are the UKF's.
  report.tracking[eval::metrics::kMethodUkf] = mot;
  report.info = r.info;
  report.info["fusion"] = {{"detections_received", r.fusion_stats.detections_received},
                           {"detections_applied", r.fusion_stats.detections_applied},
                           {"detections_dropped_late", r.fusion_stats.detections_dropped_late},
                           {"tracks_created", r.fusion_stats.tracks_created},
                           {"tracks_removed", r.fusion_stats.tracks_removed},
                           {"max_tracks_alive", r.fusion_stats.max_tracks_alive},
                           {"joints_gated_out", r.fusion_stats.joints_gated_out},
                           {"joints_reset_by_gate", r.fusion_stats.joints_reset_by_gate},
                           {"joints_reset_by_depth", r.fusion_stats.joints_reset_by_depth},
                           {"skeletons_explained", r.fusion_stats.skeletons_explained},
                           {"bone_length_updates", r.fusion_stats.bone_length_updates},
                           {"chains_mirrored", r.fusion_stats.chains_mirrored},
                           {"track_chains_flipped", r.fusion_stats.track_chains_flipped}};
  report.info["latency"] = {{"buffering_s", stats_json(r.buffering_latency_s)},
                            {"capture_to_fused_ms", stats_json(r.latency_ms)}};
  report.info["compute_ms_per_capture"] = {{"simulate", stats_json(r.times.simulate_ms)},
                                           {"detect", stats_json(r.times.detect_ms)},
                                           {"fuse", stats_json(r.times.fuse_ms)}};

  const std::map<std::string, const eval::metrics::MotAccumulator*> tracking = {
      {eval::metrics::kMethodUkf, r.tracking.get()}};
  eval::report::write_standard_figures(dir, r.pose, tracking, r.stamp_of_frame, report);
  std::map<std::string, std::vector<eval::metrics::PoseSample>> samples;
  for (const auto& [method, acc] : r.pose.methods()) samples[method] = acc.samples();
  core::io::write_file_atomic(dir / "samples.csv", eval::report::samples_csv(samples));
  eval::report::write_run_report(dir, report);
  const std::optional<std::string> no_html = eval::report::write_report_html(
      dir, report, eval::report::chart_series(r.pose, tracking, r.stamp_of_frame), r.playback);
  if (no_html) {
    std::cerr << *no_html << "\n";
    return {dir / "report.md", std::nullopt};
  }
  return {dir / "report.md", dir / "report.html"};
}

std::string bench_summary(const BenchResult& r) {
  std::ostringstream out;
  out << "scene " << r.scene_name << ": " << r.cameras_used << " cameras, " << r.captures << " captures, backend "
      << r.backend << "\n";
  if (r.info.contains("renderer"))
    out << "renderer: " << r.info["renderer"].get<std::string>() << ", " << r.info.value("simulator_threads", 1)
        << " simulator thread(s)" << renderer_processes_text(r.info.value("renderer_processes", 0)) << "\n";
  out << "method   MPJPE mm   PA-MPJPE mm   reproj C0 px   PCK@100   coverage   in 2+ views: PCK@100   coverage\n";
  for (const auto& [method, acc] : r.pose.methods()) {
    const eval::metrics::PoseSummary& s = acc.summary();
    char line[200];
    std::snprintf(line, sizeof line, "%-8s %8s   %11s   %12s   %7s   %8s                %7s   %8s\n", method.c_str(),
                  fixed(s.overall.error_mm.mean()).c_str(), fixed(s.overall.pa_error_mm.mean()).c_str(),
                  fixed(s.overall.reprojection_px.mean()).c_str(), fixed(100 * s.overall.pck(1)).c_str(),
                  fixed(100 * s.overall.coverage()).c_str(), fixed(100 * s.in_two_views.pck(1)).c_str(),
                  fixed(100 * s.in_two_views.coverage()).c_str());
    out << line;
  }
  const eval::metrics::MotSummary m = r.tracking->summary();
  out << "tracking: MOTA " << fixed(m.mota, 3) << ", MOTP " << fixed(m.motp, 3) << " m, IDF1 " << fixed(m.idf1, 3)
      << ", id switches " << m.switches << ", fragmentations " << m.fragmentations << ", tracks created "
      << r.fusion_stats.tracks_created << "\n";
  const tracker::fusion::FusionStats& f = r.fusion_stats;
  const std::uint64_t depths = f.depths_applied + f.depths_rejected;
  out << "joint measurements: depths applied " << f.depths_applied << ", rejected " << f.depths_rejected << " ("
      << fixed(depths > 0 ? 100.0 * static_cast<double>(f.depths_rejected) / static_cast<double>(depths) : 0.0, 1)
      << " %), bearings alone " << f.bearings_alone << ", gated out " << f.joints_gated_out
      << ", filters reset along the ray " << f.joints_reset_by_depth << "\n";
  out << "latency capture->fused: " << fixed(r.latency_ms.mean()) << " ms mean (buffering "
      << fixed(1000 * r.buffering_latency_s.mean()) << " ms); compute per capture: simulate "
      << fixed(r.times.simulate_ms.mean()) << " ms, detect " << fixed(r.times.detect_ms.mean(), 2) << " ms, fuse "
      << fixed(r.times.fuse_ms.mean(), 3) << " ms\n";
  return out.str();
}

}  // namespace mvskel::pipeline
