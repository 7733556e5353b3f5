// Fusion node cost and memory. Targets: p50 <= 50 us per detection message for 5 people
// of 15 joints on one core, linear in people; memory flat over a one-hour simulated run.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mvskel/tracker/fusion/fusion.hpp"
#include "support/synthetic.hpp"

namespace {

using namespace mvskel;

// n people in a grid 1.2 m apart drifting slowly together (their separation never changes, and
// they stay in front of both cameras), seen by two cameras at 30 Hz each; every detection message
// holds all n skeletons and every skeleton is associated.
std::vector<test::synthetic::Walker> crowd(int n) {
  std::vector<test::synthetic::Walker> people;
  for (int i = 0; i < n; ++i) {
    test::synthetic::Walker w;
    w.start_xy_m = {-2.4 + 1.2 * (i % 5), -1.8 + 1.2 * (i / 5)};
    w.velocity_mps = {0.02, 0.01};
    people.push_back(w);
  }
  return people;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void BM_FusionPerDetectionMessage(benchmark::State& state) {
  const int people = static_cast<int>(state.range(0));
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  test::synthetic::Options o;
  o.duration_s = 40.0;
  const auto detections = test::synthetic::generate(rig, crowd(people), o);
  tracker::fusion::FusionSettings s;
  s.late_window_s = 0.0;  // apply each message as the next arrives: the cost measured is one apply
  tracker::fusion::Fusion fusion(rig, s);
  const std::size_t warm = 60;  // 1 s: tracks exist and are validated
  for (std::size_t i = 0; i < warm; ++i) fusion.push(detections[i]);
  std::uint64_t skeletons = 0, associated = 0;
  fusion.set_hooks({nullptr, [&](const tracker::fusion::FusionUpdate& u) {
                      skeletons += u.detection->skeletons.size();
                      associated += u.associations.size();
                    }});
  std::vector<double> us;
  us.reserve(detections.size());
  std::size_t i = warm;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    fusion.push(detections[i++]);
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  double sum = 0.0;
  for (double v : us) sum += v;
  state.counters["mean_us"] = sum / static_cast<double>(us.size());
  state.counters["p50_us"] = percentile(us, 0.5);
  state.counters["p90_us"] = percentile(us, 0.9);
  state.counters["p99_us"] = percentile(us, 0.99);
  state.counters["p50_us_per_person"] = percentile(us, 0.5) / people;
  state.counters["tracks"] = static_cast<double>(fusion.tracks_alive());
  state.counters["associated_fraction"] = skeletons ? static_cast<double>(associated) / static_cast<double>(skeletons) : 0.0;
  if (fusion.tracks_alive() != static_cast<std::size_t>(people)) state.SkipWithError("track count differs from people");
}
BENCHMARK(BM_FusionPerDetectionMessage)->Arg(1)->Arg(5)->Arg(20)->Iterations(2000)->Unit(benchmark::kMicrosecond);

// One simulated hour: two cameras at 30 Hz, a person crossing the room every 50 s, 0.2 random
// false-positive skeletons per message; detections generated a minute at a time so the benchmark
// itself holds little memory. Reports the node's reserved heap at 1 min and at the end.
void BM_FusionOneHourMemory(benchmark::State& state) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  for (auto _ : state) {
    tracker::fusion::Fusion fusion(rig, tracker::fusion::FusionSettings{});
    std::size_t bytes_1min = 0;
    const double hour = 3600.0;
    for (double start = 0.0; start < hour; start += 60.0) {
      std::vector<test::synthetic::Walker> people;
      for (int k = static_cast<int>(start / 50.0) - 1; k <= static_cast<int>((start + 60.0) / 50.0); ++k) {
        if (k < 0) continue;
        test::synthetic::Walker w;
        w.start_xy_m = {-2.0 - 0.5 * 50.0 * k, 0.3 * (k % 3)};
        w.velocity_mps = {0.5, 0.0};
        w.visible_from_s = 50.0 * k;
        w.visible_until_s = 50.0 * k + 8.0;
        people.push_back(w);
      }
      test::synthetic::Options o;
      o.start_s = start;
      o.duration_s = std::nextafter(start + 60.0, 0.0);
      o.false_positives_per_frame = 0.2;
      o.seed = 11;
      for (const core::Detection& d : test::synthetic::generate(rig, people, o)) fusion.push(d);
      if (start == 0.0) bytes_1min = fusion.reserved_bytes();
    }
    fusion.flush();
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const tracker::fusion::FusionStats& st = fusion.stats();
    state.counters["detections"] = static_cast<double>(st.detections_applied);
    state.counters["tracks_created"] = static_cast<double>(st.tracks_created);
    state.counters["tracks_alive_end"] = static_cast<double>(fusion.tracks_alive());
    state.counters["tracks_alive_max"] = static_cast<double>(st.max_tracks_alive);
    state.counters["node_bytes_1min"] = static_cast<double>(bytes_1min);
    state.counters["node_bytes_end"] = static_cast<double>(fusion.reserved_bytes());
    state.counters["peak_rss_MiB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
  }
}
BENCHMARK(BM_FusionOneHourMemory)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
