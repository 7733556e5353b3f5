// `mvskel bench scene.yaml [-o DIR]`: the main job. Simulator -> detector per camera -> fusion
// (UKF, with MAF_30 / MAF_40 and the raw single-view skeletons on the same detections), scored
// against exact ground truth; a terminal summary, and in DIR a JSON with every figure, CSV tables
// and a Markdown report with PNG plots.
#include <iostream>
#include <string>
#include <vector>

#include "mvskel/pipeline/bench.hpp"
#include "mvskel/pipeline/bench_report.hpp"
#include "mvskel/sim/render/gl_context.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "number_checks.hpp"
#include "progress.hpp"
#include "renderer_options.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct BenchArgs {
  std::string scene;
  std::string out_dir;
  double duration_s = 0;
  std::string backend;
  std::vector<std::string> cameras;
  RendererArgs renderer;
  int sim_threads = 0;
  bool paper = false;
};

int run(const BenchArgs& a) {
  const sim::scene::Scene scene = sim::scene::load_scene(a.scene);
  pipeline::BenchOptions opts;
  if (a.duration_s > 0) opts.duration_s = a.duration_s;
  opts.backend = a.backend;
  opts.cameras = a.cameras;
  opts.gl = a.renderer.gl_api();
  opts.sim_threads = a.sim_threads;
  opts.renderer_processes = a.renderer.processes();
  opts.paper = a.paper;

  std::unique_ptr<cli::ProgressBar> progress;
  const pipeline::BenchResult r = pipeline::run_bench(scene, opts, [&](std::size_t done, std::size_t total) {
    if (!progress) progress = std::make_unique<cli::ProgressBar>("bench", total);
    progress->update(done);
  });
  if (progress) progress->finish();
  std::cout << pipeline::bench_summary(r);
  if (!a.out_dir.empty()) {
    const pipeline::BenchReportFiles report = pipeline::write_bench_report(a.out_dir, r);
    std::cout << "report: " << report.markdown.string() << "\n";
    if (report.html) std::cout << "report.html: " << report.html->string() << "\n";
  }
  return 0;
}

const cli::Registration reg{{"bench", "Simulate, detect, fuse and score a scene end to end (the main job)",
  [](CLI::App& app) -> std::function<int()> {
    auto args = std::make_shared<BenchArgs>();
    app.add_option("scene", args->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
    app.add_option("-o,--out", args->out_dir, "Write the report (JSON, CSV, Markdown, PNG) into this folder");
    app.add_option("--duration", args->duration_s, "Override the scene's duration (s, at most 3600)")
        ->check(cli::scene_duration());
    app.add_option("--backend", args->backend, "Override the detector backend: simulated, cnn (the scene's CNN model), movenet, "
                   "posenet or openpose (needs the scene's detector.cnn.openpose files)")
        ->check(CLI::IsMember({"simulated", "cnn", "movenet", "posenet", "openpose"}));
    app.add_flag("--paper", args->paper,
                 "The paper's system: tracker preset paper (isotropic 3D positions, no outlier gate, every joint "
                 "output) and no inward offsets, instead of the scene's settings");
    app.add_option("--cameras", args->cameras, "Only these cameras, comma-separated names")->delimiter(',');
    add_renderer_options(app, args->renderer);
    app.add_option("--sim-threads", args->sim_threads, "Simulator worker threads (0: one per core)")
        ->check(CLI::NonNegativeNumber);
    return [args] { return run(*args); };
  }}};

}  // namespace
}  // namespace mvskel::cli
