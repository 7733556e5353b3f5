// `mvskel paper-table`: the paper's Table I on our data. Runs scenes/paper_{1,2,4}cam.yaml (one
// person moving freely in a 4-Kinect network; the 1- and 2-camera networks are subsets with the
// same C0) end to end and prints Table I's layout (reprojection error on C0, eq. 7), the same
// table in MPJPE, and the UKF's improvement over MAF_30 / MAF_40 beside the paper's claims.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/eval/report/table_i.hpp"
#include "mvskel/pipeline/bench.hpp"
#include "mvskel/pipeline/bench_report.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "number_checks.hpp"
#include "progress.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;

struct PaperArgs {
  std::string scenes_dir = MVSKEL_SOURCE_DIR "/scenes";
  std::string out_dir;
  double duration_s = 0;
  std::string backend;
};

// The paper's text (section IV): the improvement over the baselines is 50-60 % for the 1- and
// 2-camera networks and 18-32 % for the 4-camera network.
std::string claim_for(const std::string& network) {
  return network == "4-camera network" ? "18-32 %" : "50-60 %";
}

std::string verdict(const eval::report::Improvement& imp) {
  const double lo = imp.network == "4-camera network" ? 18.0 : 50.0;
  const double hi = imp.network == "4-camera network" ? 32.0 : 60.0;
  if (imp.mean_percent >= lo && imp.mean_percent <= hi) return "agrees";
  if (imp.mean_percent > hi) return "larger than claimed";
  if (imp.mean_percent > 0) return "smaller than claimed";
  return "does not reproduce (UKF not better)";
}

int run(const PaperArgs& a) {
  const std::vector<std::pair<std::string, std::string>> networks = {
      {"single-camera network", "paper_1cam.yaml"}, {"2-camera network", "paper_2cam.yaml"},
      {"4-camera network", "paper_4cam.yaml"}};
  std::vector<pipeline::BenchResult> results;
  for (const auto& [network, file] : networks) {
    const sim::scene::Scene scene = sim::scene::load_scene(fs::path(a.scenes_dir) / file);
    pipeline::BenchOptions opts;
    if (a.duration_s > 0) opts.duration_s = a.duration_s;
    opts.backend = a.backend;
    std::unique_ptr<cli::ProgressBar> bar;
    results.push_back(pipeline::run_bench(scene, opts, [&](std::size_t done, std::size_t total) {
      if (!bar) bar = std::make_unique<cli::ProgressBar>(file, total);
      bar->update(done);
    }));
    if (bar) bar->finish();
  }
  std::vector<eval::report::NetworkEvaluation> evals;
  for (std::size_t i = 0; i < networks.size(); ++i) evals.push_back({networks[i].first, &results[i].pose});

  const auto reproj = eval::report::table_i_rows(
      evals, {eval::metrics::kMethodMaf30, eval::metrics::kMethodMaf40, eval::metrics::kMethodUkf},
      eval::report::TableMetric::ReprojectionPx);
  const auto mpjpe = eval::report::table_i_rows(
      evals, {eval::metrics::kMethodMaf30, eval::metrics::kMethodMaf40, eval::metrics::kMethodUkf},
      eval::report::TableMetric::ErrorMm);
  std::ostringstream md;
  md << "# Table I on simulated data\n\nScenes: " << a.scenes_dir << "/paper_{1,2,4}cam.yaml, backend "
     << results.front().backend << ", " << results.front().info["duration_s"].get<double>()
     << " s each.\n\n## Reprojection error on C0 (px, eq. 7), mean ± std\n\n"
     << eval::report::table_i_markdown(reproj) << "\n## Position error (MPJPE, mm), mean ± std\n\n"
     << eval::report::table_i_markdown(mpjpe)
     << "\n## Improvement of the UKF over the baselines (reprojection error)\n\n"
     << eval::report::improvements_markdown(eval::report::improvements(reproj)) << "\n"
     << "| Network | Baseline | Ours (mean over joints) | Paper's claim | Verdict |\n|---|---|---|---|---|\n";
  for (const auto& imp : eval::report::improvements(reproj)) {
    char pct[32];
    std::snprintf(pct, sizeof pct, "%.1f %%", imp.mean_percent);
    md << "| " << imp.network << " | " << imp.baseline << " | " << pct << " | " << claim_for(imp.network) << " | "
       << verdict(imp) << " |\n";
  }
  md << "\n## Tracking\n\n| Network | MOTA | IDF1 | id switches | tracks created |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < networks.size(); ++i) {
    const auto m = results[i].tracking->summary();
    char row[160];
    std::snprintf(row, sizeof row, "| %s | %.3f | %.3f | %lld | %llu |\n", networks[i].first.c_str(), m.mota, m.idf1,
                  static_cast<long long>(m.switches),
                  static_cast<unsigned long long>(results[i].fusion_stats.tracks_created));
    md << row;
  }
  std::cout << md.str();
  if (!a.out_dir.empty()) {
    core::io::write_file_atomic(fs::path(a.out_dir) / "paper_table.md", md.str());
    for (std::size_t i = 0; i < networks.size(); ++i)
      pipeline::write_bench_report(fs::path(a.out_dir) / fs::path(networks[i].second).stem(), results[i]);
    std::cout << "\nwritten: " << (fs::path(a.out_dir) / "paper_table.md").string() << "\n";
  }
  return 0;
}

const cli::Registration reg{{"paper-table", "Reproduce the paper's Table I (1-, 2-, 4-camera networks x MAF_30, MAF_40, UKF)",
  [](CLI::App& app) -> std::function<int()> {
    auto args = std::make_shared<PaperArgs>();
    app.add_option("--scenes", args->scenes_dir, "Folder with paper_1cam.yaml, paper_2cam.yaml, paper_4cam.yaml")
        ->check(CLI::ExistingDirectory);
    app.add_option("-o,--out", args->out_dir, "Also write paper_table.md and one bench report per network here");
    app.add_option("--duration", args->duration_s, "Override the scenes' duration (s, at most 3600)")
        ->check(cli::scene_duration());
    app.add_option("--backend", args->backend, "Override the detector backend: simulated, cnn (the scene's CNN model), movenet, "
                   "posenet or openpose (needs the scene's detector.cnn.openpose files)")
        ->check(CLI::IsMember({"simulated", "cnn", "movenet", "posenet", "openpose"}));
    return [args] { return run(*args); };
  }}};

}  // namespace
}  // namespace mvskel::cli
