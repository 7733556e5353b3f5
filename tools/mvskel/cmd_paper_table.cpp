// `mvskel paper-table`: the paper's Table I on our data. Runs scenes/paper_{1,2,4}cam.yaml (one
// person moving freely in a 4-Kinect network; the 1- and 2-camera networks are subsets with the
// same C0) end to end twice: with the paper's system (BenchOptions::paper: tracker preset paper,
// no inward offsets), which gives the MAF_30 / MAF_40 baselines and the paper's UKF, and with the
// defaults (ours). Prints Table I's layout (reprojection error on C0, eq. 7) and the same table in
// MPJPE with the three methods and ours side by side, both UKFs' improvements over the baselines
// beside the paper's claims, and the 3D figures (MPJPE, PCK@100, coverage) of both.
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

// The rows of one Table I: the paper's run gives the baselines and its UKF, ours its UKF.
constexpr const char* kPaperUkf = "UKF (paper)";
constexpr const char* kOurUkf = "UKF (ours)";

std::vector<eval::report::TableIRow> table_rows(const std::vector<std::string>& networks,
                                                const std::vector<pipeline::BenchResult>& paper,
                                                const std::vector<pipeline::BenchResult>& ours,
                                                eval::report::TableMetric metric) {
  std::vector<eval::report::TableIRow> rows;
  const auto add = [&](const std::string& network, const pipeline::BenchResult& r, const std::string& method,
                       const std::string& label) {
    if (const eval::metrics::PoseAccumulator* acc = r.pose.find(method))
      rows.push_back(eval::report::table_i_row(network, label, acc->summary(), metric));
  };
  for (std::size_t i = 0; i < networks.size(); ++i) {
    add(networks[i], paper[i], eval::metrics::kMethodMaf30, eval::metrics::kMethodMaf30);
    add(networks[i], paper[i], eval::metrics::kMethodMaf40, eval::metrics::kMethodMaf40);
    add(networks[i], paper[i], eval::metrics::kMethodUkf, kPaperUkf);
    add(networks[i], ours[i], eval::metrics::kMethodUkf, kOurUkf);
  }
  return rows;
}

// A UKF's improvements over the two MAF baselines (not over the other UKF).
std::vector<eval::report::Improvement> over_baselines(const std::vector<eval::report::TableIRow>& rows,
                                                      const std::string& method) {
  std::vector<eval::report::Improvement> out;
  for (const auto& imp : eval::report::improvements(rows, method))
    if (imp.baseline.rfind("MAF_", 0) == 0) out.push_back(imp);
  return out;
}

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", v);
  return buf;
}

int run(const PaperArgs& a) {
  const std::vector<std::pair<std::string, std::string>> networks = {
      {"single-camera network", "paper_1cam.yaml"}, {"2-camera network", "paper_2cam.yaml"},
      {"4-camera network", "paper_4cam.yaml"}};
  std::vector<pipeline::BenchResult> paper, ours;
  std::vector<std::string> names;
  for (const auto& [network, file] : networks) {
    const sim::scene::Scene scene = sim::scene::load_scene(fs::path(a.scenes_dir) / file);
    names.push_back(network);
    for (const bool as_paper : {true, false}) {
      pipeline::BenchOptions opts;
      if (a.duration_s > 0) opts.duration_s = a.duration_s;
      opts.backend = a.backend;
      opts.paper = as_paper;
      std::unique_ptr<cli::ProgressBar> bar;
      const std::string label = file + (as_paper ? " (paper)" : " (ours)");
      (as_paper ? paper : ours).push_back(pipeline::run_bench(scene, opts, [&](std::size_t done, std::size_t total) {
        if (!bar) bar = std::make_unique<cli::ProgressBar>(label, total);
        bar->update(done);
      }));
      if (bar) bar->finish();
    }
  }
  const auto reproj = table_rows(names, paper, ours, eval::report::TableMetric::ReprojectionPx);
  const auto mpjpe = table_rows(names, paper, ours, eval::report::TableMetric::ErrorMm);
  eval::report::TableIOptions table_options;
  table_options.bold_method = kOurUkf;
  std::ostringstream md;
  md << "# Table I on simulated data\n\nScenes: " << a.scenes_dir << "/paper_{1,2,4}cam.yaml, backend "
     << ours.front().backend << ", " << ours.front().info["duration_s"].get<double>()
     << " s each. MAF_30, MAF_40 and UKF (paper): the paper's system (`tracker: preset: paper`, no inward "
        "offsets; the baselines are fed what the paper's UKF is fed). UKF (ours): the defaults.\n\n"
     << "## Reprojection error on C0 (px, eq. 7), mean ± std\n\n"
     << eval::report::table_i_markdown(reproj, table_options) << "\n## Position error (MPJPE, mm), mean ± std\n\n"
     << eval::report::table_i_markdown(mpjpe, table_options)
     << "\n## Improvement of each UKF over the baselines (reprojection error)\n\n"
     << "| Network | Baseline | UKF (paper) | UKF (ours) | Paper's claim | Verdict on the paper's UKF |\n"
        "|---|---|---|---|---|---|\n";
  const auto paper_imp = over_baselines(reproj, kPaperUkf);
  const auto our_imp = over_baselines(reproj, kOurUkf);
  for (const auto& imp : paper_imp) {
    std::string mine = "n/a";
    for (const auto& o : our_imp)
      if (o.network == imp.network && o.baseline == imp.baseline) mine = percent(o.mean_percent);
    md << "| " << imp.network << " | " << imp.baseline << " | " << percent(imp.mean_percent) << " | " << mine << " | "
       << claim_for(imp.network) << " | " << verdict(imp) << " |\n";
  }
  md << "\n## In 3D, all joints\n\n| Network | Method | MPJPE mm | PCK@100 | coverage |\n|---|---|---|---|---|\n";
  const auto overall_row = [&](const std::string& network, const pipeline::BenchResult& r, const std::string& method,
                               const std::string& label) {
    const eval::metrics::PoseAccumulator* acc = r.pose.find(method);
    if (!acc) return;
    const auto& o = acc->summary().overall;
    char row[200];
    std::snprintf(row, sizeof row, "| %s | %s | %.1f | %.1f %% | %.1f %% |\n", network.c_str(), label.c_str(),
                  o.error_mm.mean(), 100.0 * o.pck(1), 100.0 * o.coverage());
    md << row;
  };
  for (std::size_t i = 0; i < names.size(); ++i) {
    overall_row(names[i], paper[i], eval::metrics::kMethodMaf30, eval::metrics::kMethodMaf30);
    overall_row(names[i], paper[i], eval::metrics::kMethodMaf40, eval::metrics::kMethodMaf40);
    overall_row(names[i], paper[i], eval::metrics::kMethodUkf, kPaperUkf);
    overall_row(names[i], ours[i], eval::metrics::kMethodUkf, kOurUkf);
  }
  md << "\n## Tracking\n\n| Network | System | MOTA | IDF1 | id switches | tracks created |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < names.size(); ++i)
    for (const auto* r : {&paper[i], &ours[i]}) {
      const auto m = r->tracking->summary();
      char row[200];
      std::snprintf(row, sizeof row, "| %s | %s | %.3f | %.3f | %lld | %llu |\n", names[i].c_str(),
                    r == &paper[i] ? "paper" : "ours", m.mota, m.idf1, static_cast<long long>(m.switches),
                    static_cast<unsigned long long>(r->fusion_stats.tracks_created));
      md << row;
    }
  std::cout << md.str();
  if (!a.out_dir.empty()) {
    core::io::write_file_atomic(fs::path(a.out_dir) / "paper_table.md", md.str());
    for (std::size_t i = 0; i < networks.size(); ++i) {
      const std::string stem = fs::path(networks[i].second).stem().string();
      pipeline::write_bench_report(fs::path(a.out_dir) / (stem + "_paper"), paper[i]);
      pipeline::write_bench_report(fs::path(a.out_dir) / stem, ours[i]);
    }
    std::cout << "\nwritten: " << (fs::path(a.out_dir) / "paper_table.md").string() << "\n";
  }
  return 0;
}

const cli::Registration reg{{"paper-table", "Reproduce the paper's Table I (1-, 2-, 4-camera networks x MAF_30, MAF_40, the paper's UKF and ours)",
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
