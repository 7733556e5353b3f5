// `mvskel sweep sweep.yaml [-o DIR] [-j N]`: a grid of bench runs over scene / sensor / detector /
// tracker parameters (docs/sweep.md). Each run is a child process (`mvskel sweep-run`, hidden):
// the OSMesa renderer, OpenCV's thread pool and the CNN keep per-process state we have not proven
// safe to share between threads, and a crash or Ctrl-C then costs at most the runs in flight.
// Results: DIR/runs/<run id>.json (atomic, one per run), DIR/results.csv (grid order, rebuilt
// after each run), DIR/wall_times.csv, DIR/plot_*.png. A rerun skips finished runs. With
// --jobs-file the same runs become a job list for GNU parallel (across hosts), --gather collects them.
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/pipeline/child_process.hpp"
#include "mvskel/pipeline/sweep_file.hpp"
#include "mvskel/pipeline/sweep_point.hpp"
#include "mvskel/pipeline/sweep_run.hpp"
#include "mvskel/pipeline/sweep_table.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) { g_interrupted = 1; }

struct SweepArgs {
  std::string sweep;
  std::string out_dir;
  int jobs = 0;
  bool check_only = false;
  std::string jobs_file;  // write the runs as a job list (GNU parallel) instead of running them
  std::string program;    // the mvskel those jobs start (default: this one)
  bool gather = false;    // only gather finished runs into the tables
};

std::string read_text(const fs::path& p) { return core::io::read_file(p).value_or(""); }  // "" when unreadable

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// Temporary files of atomic writes (".<stem>.tmp<pid>_<n>.<ext>", core/atomic_file.cpp) and of run
// logs (".<run id>.log.tmp") left by an interrupted run: never results, removed before and after a
// sweep. Only names this command writes are touched (DIR may hold other files).
bool is_sweep_temporary(const std::string& name, bool in_runs) {
  if (name.size() < 2 || name[0] != '.') return false;
  const std::string rest = name.substr(1);
  if (in_runs) {
    return rest.size() > 16 && rest.find_first_not_of("0123456789abcdef") == 16 &&
           (rest.compare(16, 4, ".tmp") == 0 || rest.compare(16, 8, ".log.tmp") == 0);
  }
  for (const char* stem : {"results.tmp", "wall_times.tmp"})
    if (rest.rfind(stem, 0) == 0) return true;
  return rest.rfind("plot_", 0) == 0 && rest.find(".tmp") != std::string::npos;
}

void remove_temporaries(const fs::path& dir, bool in_runs) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && is_sweep_temporary(e.path().filename().string(), in_runs)) fs::remove(e.path(), ec);
}

// A stored result counts as finished only if it was made from the very same parameters and
// scene text (the fingerprint); anything else (a half edited sweep, a changed base scene) reruns.
json finished_result(const fs::path& file, const json& parameters, const std::string& fingerprint) {
  if (!fs::is_regular_file(file)) return nullptr;
  try {
    json r = json::parse(read_text(file));
    if (r.value("fingerprint", "") == fingerprint && r.value("parameters", json()) == parameters) return r;
  } catch (const json::exception&) {
  }
  return nullptr;
}

std::string describe(const pipeline::SweepSpec& spec, const json& parameters) {
  std::string s;
  for (const auto& axis : spec.axes)
    s += (s.empty() ? "" : ", ") + axis.name + " = " +
         (parameters.at(axis.name).is_string() ? parameters.at(axis.name).get<std::string>() : parameters.at(axis.name).dump());
  if (parameters.contains("seed")) s += ", seed " + parameters.at("seed").dump();
  return s;
}

std::string figure(const json& figures, const std::string& name, int decimals) {
  const json& v = figures.value(name, json());
  if (!v.is_number()) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v.get<double>());
  return buf;
}

pid_t spawn_run(const fs::path& exe, const fs::path& sweep, const fs::path& out, std::size_t index,
                const std::string& run_id, const fs::path& log) {
  return pipeline::spawn_logged({exe.string(), "sweep-run", sweep.string(), "--index", std::to_string(index),
                                 "--run-id", run_id, "--out", out.string()},
                                log);
}

void write_tables(const fs::path& out, const pipeline::SweepSpec& spec,
                  const std::vector<pipeline::SweepPoint>& points, const std::vector<json>& results) {
  core::io::write_file_atomic(out / "results.csv", pipeline::sweep_results_csv(spec, points, results));
  core::io::write_file_atomic(out / "wall_times.csv", pipeline::sweep_wall_times_csv(points, results));
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// One line per run still to do, each the command that does it (what `mvskel sweep` itself starts),
// for GNU parallel or any batch system: the run writes DIR/runs/<run id>.json, which a later
// `mvskel sweep --gather` (or a plain rerun) picks up. Absolute paths: every host must see the
// same files (docs/sweep.md).
void write_job_list(const fs::path& file, const fs::path& program, const fs::path& sweep, const fs::path& out,
                    const std::vector<pipeline::SweepPoint>& points, const std::vector<std::size_t>& queue) {
  std::string text;
  for (std::size_t i : queue)
    text += shell_quoted(program.string()) + " sweep-run " + shell_quoted(sweep.string()) + " --index " +
            std::to_string(i) + " --run-id " + points[i].run_id + " --out " + shell_quoted(out.string()) + "\n";
  core::io::write_file_atomic(file, text);
}

// The tables and plots of what has finished; the summary line.
void write_outputs(const fs::path& out, const pipeline::SweepSpec& spec, const std::vector<pipeline::SweepPoint>& points,
                   const std::vector<json>& results, std::size_t finished) {
  write_tables(out, spec, points, results);
  for (const fs::path& plot : pipeline::write_sweep_plots(out, spec, points, results))
    std::cout << "plot: " << plot.string() << "\n";
  std::cout << "results: " << (out / "results.csv").string() << " (" << finished << " rows)\n";
}

int run_sweep(const SweepArgs& a) {
  using namespace mvskel::pipeline;
  const fs::path sweep_file = fs::absolute(a.sweep);
  const pipeline::SweepSpec spec = pipeline::load_sweep(sweep_file);
  const std::vector<pipeline::SweepPoint> points = pipeline::expand_grid(spec);
  std::string shape;
  for (const pipeline::SweepAxis& axis : spec.axes)
    shape += (shape.empty() ? "" : " x ") + axis.name + " (" + std::to_string(axis.values.size()) + ")";
  if (!spec.seeds.empty()) shape += " x seeds (" + std::to_string(spec.seeds.size()) + ")";
  std::cout << "sweep " << a.sweep << ": " << points.size() << " runs: " << shape << ", base scene "
            << spec.base_scene.lexically_normal().string() << "\n";
  pipeline::validate_sweep(spec, points);  // every value and every point through the loader, before any run
  if (a.check_only) {
    for (const pipeline::SweepPoint& p : points)
      std::cout << "run " << p.index << " " << p.run_id << ": " << describe(spec, pipeline::point_parameters(spec, p))
                << "\n";
    std::cout << "OK\n";
    return 0;
  }

  const fs::path out = fs::absolute(a.out_dir.empty() ? sweep_file.stem().string() + "_sweep" : a.out_dir);
  const fs::path runs = out / "runs";
  fs::create_directories(runs);
  remove_temporaries(out, false);
  remove_temporaries(runs, true);

  std::vector<json> results(points.size());
  std::vector<std::size_t> queue;
  for (const pipeline::SweepPoint& p : points) {
    results[p.index] = finished_result(runs / (p.run_id + ".json"), pipeline::point_parameters(spec, p),
                                       pipeline::point_fingerprint(spec, p));
    if (results[p.index].is_null()) queue.push_back(p.index);
  }
  const std::size_t skipped = points.size() - queue.size();
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::cout << "skipped " << skipped << " finished runs, " << queue.size() << " to run with -j " << jobs << "; output "
            << out.string() << "\n"
            << std::flush;
  write_tables(out, spec, points, results);

  if (!a.jobs_file.empty()) {
    const fs::path program = a.program.empty() ? fs::read_symlink("/proc/self/exe") : fs::path(a.program);
    write_job_list(fs::absolute(a.jobs_file), program, sweep_file, out, points, queue);
    std::cout << queue.size() << " jobs written to " << a.jobs_file << "; run them, e.g. `parallel < " << a.jobs_file
              << "` (add --sshlogin to spread them over hosts), then `mvskel sweep " << a.sweep << " -o "
              << out.string() << " --gather`\n";
    return 0;
  }
  if (a.gather) {
    write_outputs(out, spec, points, results, skipped);
    if (!queue.empty()) {
      std::string missing;
      for (std::size_t i : queue) missing += (missing.empty() ? "" : ", ") + points[i].run_id;
      std::cerr << "mvskel: " << queue.size() << " of " << points.size() << " runs not finished: " << missing << "\n";
      return 1;
    }
    return 0;
  }

  struct sigaction sa {};
  sa.sa_handler = on_interrupt;  // no SA_RESTART: waitpid returns EINTR
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  const fs::path exe = fs::read_symlink("/proc/self/exe");
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = skipped, failed = 0;
  bool forwarded = false;
  while ((next < queue.size() && !g_interrupted) || !running.empty()) {
    while (!g_interrupted && next < queue.size() && running.size() < static_cast<std::size_t>(jobs)) {
      const pipeline::SweepPoint& p = points[queue[next++]];
      running[spawn_run(exe, sweep_file, out, p.index, p.run_id, runs / ("." + p.run_id + ".log.tmp"))] = p.index;
    }
    if (g_interrupted && !forwarded) {  // a SIGTERM reaches only us; Ctrl-C reaches the children too
      for (const auto& [pid, index] : running) kill(pid, SIGINT);
      forwarded = true;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const pipeline::SweepPoint& p = points[it->second];
    running.erase(it);
    const fs::path log = runs / ("." + p.run_id + ".log.tmp");
    const json result = WIFEXITED(status) && WEXITSTATUS(status) == 0
                            ? finished_result(runs / (p.run_id + ".json"), pipeline::point_parameters(spec, p),
                                              pipeline::point_fingerprint(spec, p))
                            : json();
    std::error_code ec;
    if (!result.is_null()) {
      results[p.index] = result;
      fs::remove(log, ec);
      write_tables(out, spec, points, results);
      const json& f = result.at("figures");
      std::cout << "[" << ++done << "/" << points.size() << "] run " << p.index << " " << p.run_id << " ("
                << describe(spec, result.at("parameters")) << "): UKF MPJPE " << figure(f, "UKF_mpjpe_mm", 1)
                << " mm, MOTA " << figure(f, "mota", 3) << ", " << figure(result, "wall_s", 1) << " s\n"
                << std::flush;
    } else if (g_interrupted) {
      fs::remove(log, ec);
    } else {
      ++failed;
      const fs::path kept = runs / (p.run_id + ".log");
      fs::rename(log, kept, ec);
      std::cerr << "run " << p.index << " " << p.run_id << " failed: " << last_line(read_text(kept)) << " (log "
                << kept.string() << ")\n";
    }
  }
  remove_temporaries(out, false);
  remove_temporaries(runs, true);
  write_tables(out, spec, points, results);
  const std::size_t finished = done;
  if (g_interrupted) {
    std::cout << "interrupted: " << finished << " of " << points.size()
              << " runs finished; the same command resumes the sweep\n";
    return 130;
  }
  write_outputs(out, spec, points, results, finished);
  if (failed > 0) {
    std::cerr << "mvskel: " << failed << " runs failed (logs in " << runs.string() << ")\n";
    return 1;
  }
  return 0;
}

struct RunArgs {
  std::string sweep;
  std::string out_dir;
  std::size_t index = 0;
  std::string run_id;
};

// The child: one grid point, its result record written atomically.
int run_one(const RunArgs& a) {
  using namespace mvskel::pipeline;
  const pipeline::SweepSpec spec = pipeline::load_sweep(a.sweep);
  const std::vector<pipeline::SweepPoint> points = pipeline::expand_grid(spec);
  if (a.index >= points.size() || points[a.index].run_id != a.run_id)
    throw core::InputError(a.sweep + ": the sweep file changed while the sweep ran (run " + std::to_string(a.index) +
                             " is no longer " + a.run_id + ")");
  const json record = pipeline::run_sweep_point(spec, points[a.index]);
  core::io::write_file_atomic(fs::path(a.out_dir) / "runs" / (a.run_id + ".json"), record.dump(2) + "\n");
  return 0;
}

const cli::Registration reg{{"sweep", "Run a grid of bench runs over scene / sensor / detector / tracker parameters",
  [](CLI::App& app) -> std::function<int()> {
    auto args = std::make_shared<SweepArgs>();
    app.add_option("sweep", args->sweep, "Sweep file (YAML, docs/sweep.md)")->required()->check(CLI::ExistingFile);
    app.add_option("-o,--out", args->out_dir, "Output folder (default: <sweep file stem>_sweep)");
    app.add_option("-j,--jobs", args->jobs, "Runs in parallel (default: the number of cores, at most 256)")
        ->check(cli::positive_at_most(256, "one child process each"));
    app.add_flag("--check", args->check_only, "Check the sweep file and every grid point, list the runs, run nothing");
    app.add_option("--jobs-file", args->jobs_file, "Write the runs still to do as a job list, one command per line "
                   "(for GNU parallel, also across hosts), and run nothing");
    app.add_option("--program", args->program, "The mvskel the job list starts (default: this one)");
    app.add_flag("--gather", args->gather, "Run nothing: gather the finished runs into results.csv and the plots "
                 "(exit 1 naming the runs not finished)");
    return [args] { return run_sweep(*args); };
  }}};

const cli::Registration reg_run{{"sweep-run", "(internal) one run of a sweep, started by mvskel sweep",
  [](CLI::App& app) -> std::function<int()> {
    app.group("");  // hidden from --help
    auto args = std::make_shared<RunArgs>();
    app.add_option("sweep", args->sweep)->required();
    app.add_option("--index", args->index)->required();
    app.add_option("--run-id", args->run_id)->required();
    app.add_option("--out", args->out_dir)->required();
    return [args] { return run_one(*args); };
  }}};

}  // namespace
}  // namespace mvskel::cli
