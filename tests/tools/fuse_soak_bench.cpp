// Soak of `mvskel fuse` streaming: one simulated hour of 4 cameras x 30 Hz x 5 people (432,000
// detection lines, about 6 GB of JSON) written into a FIFO that the program reads, so neither the
// file nor the hour is ever held whole. Prints the program's peak resident memory (VmHWM) after
// 10, 30 and 60 simulated minutes, which stays flat when the fusion and the reader hold a bounded
// state, and its throughput: detections per second of wall-clock time and per second of the
// program's own CPU time (the CPU figure is the steadier one on a shared machine).
// MVSKEL_SOAK_MINUTES shortens the run (the checkpoints past it are left out).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/core/io/rig_file.hpp"
#include "mvskel/pipeline/child_process.hpp"
#include "support/cli_run.hpp"
#include "support/synthetic.hpp"

namespace {

using namespace mvskel;
namespace fs = std::filesystem;

constexpr int kCameras = 4, kPeople = 5;
constexpr double kLeg_s = 10.0;  // each person walks 3 m back and forth, one way every 10 s

// The walkers of chunk [start_s, end_s): person p paces x in [-1.5, 1.5] m at y = -2 + p m, one
// straight leg (a synthetic::Walker, visible only during its leg) per kLeg_s.
std::vector<test::synthetic::Walker> pacing_people(double start_s, double end_s) {
  std::vector<test::synthetic::Walker> out;
  for (int p = 0; p < kPeople; ++p) {
    for (long leg = static_cast<long>(start_s / kLeg_s); static_cast<double>(leg) * kLeg_s < end_s; ++leg) {
      const double t0 = static_cast<double>(leg) * kLeg_s;
      const double from_x = leg % 2 == 0 ? -1.5 : 1.5;
      test::synthetic::Walker w;
      w.velocity_mps = {(leg % 2 == 0 ? 3.0 : -3.0) / kLeg_s, 0.0};
      w.start_xy_m = Eigen::Vector2d(from_x, -2.0 + p) - w.velocity_mps * t0;
      w.visible_from_s = t0;
      w.visible_until_s = std::nextafter(t0 + kLeg_s, 0.0);  // the next leg has the boundary frame
      out.push_back(w);
    }
  }
  return out;
}

// A field of /proc/PID/status in kB (VmHWM: peak resident memory, VmRSS: current).
double proc_status_kb(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1));
  return -1.0;
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) throw std::runtime_error("writing the detections FIFO failed (did mvskel fuse exit?)");
    done += static_cast<std::size_t>(n);
  }
}

void BM_FuseStreamingSoak(benchmark::State& state) {
  const char* minutes_env = std::getenv("MVSKEL_SOAK_MINUTES");
  const double minutes = minutes_env ? std::atof(minutes_env) : 60.0;
  const fs::path dir = fs::temp_directory_path() / ("mvskel_soak_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const core::CameraRig rig = test::synthetic::ring_rig(kCameras);
  core::io::write_rig_file(dir / "rig.yaml", rig);
  ::signal(SIGPIPE, SIG_IGN);  // a fuse that exits early is an error of write_all, not a kill

  for (auto _ : state) {
    const fs::path fifo = dir / "detections.jsonl";
    fs::remove(fifo);
    if (::mkfifo(fifo.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed");
    // Tracks once a second: a line after every detection would be ~13 GB for the hour.
    const pid_t pid = pipeline::spawn_logged({test::kMvskelBinary, "fuse", fifo.string(), "--rig",
                                              (dir / "rig.yaml").string(), "-o", (dir / "tracks.jsonl").string(),
                                              "--rate-hz", "1"},
                                             dir / "fuse.log");
    const auto t0 = std::chrono::steady_clock::now();
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    std::uint64_t lines = 0, bytes = 0;
    std::string chunk;
    for (double start = 0.0; start < minutes * 60.0; start += 60.0) {
      test::synthetic::Options o;
      o.start_s = start;
      o.duration_s = std::nextafter(start + 60.0, 0.0);
      o.seed = 7;
      chunk.clear();
      for (const core::Detection& d : test::synthetic::generate(rig, pacing_people(start, start + 60.0), o)) {
        chunk += core::io::format_detection_line(d);
        chunk += '\n';
        ++lines;
      }
      bytes += chunk.size();
      write_all(fd, chunk);
      const int minute = static_cast<int>(start / 60.0) + 1;
      if (minute == 10 || minute == 30 || minute == 60) {
        state.counters["peak_rss_MiB_" + std::to_string(minute) + "min"] = proc_status_kb(pid, "VmHWM") / 1024.0;
        state.counters["rss_MiB_" + std::to_string(minute) + "min"] = proc_status_kb(pid, "VmRSS") / 1024.0;
      }
    }
    ::close(fd);
    int status = 0;
    rusage ru{};
    ::wait4(pid, &status, 0, &ru);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError(("mvskel fuse failed: " + test::read_text(dir / "fuse.log")).c_str());
      break;
    }
    const double cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    state.counters["detections"] = static_cast<double>(lines);
    state.counters["input_MB"] = static_cast<double>(bytes) / 1e6;
    state.counters["fuse_peak_rss_MiB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
    state.counters["detections_per_wall_s"] = static_cast<double>(lines) / wall_s;
    state.counters["detections_per_fuse_cpu_s"] = static_cast<double>(lines) / cpu_s;
    state.counters["fuse_cpu_s"] = cpu_s;
    state.counters["simulated_s_per_wall_s"] = minutes * 60.0 / wall_s;
    std::fprintf(stderr, "%s", test::read_text(dir / "fuse.log").c_str());  // fuse's summary line
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_FuseStreamingSoak)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
