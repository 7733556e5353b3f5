// What writing a capture to files costs, per file type and zlib level, on one real capture of the
// default scene (scenes/default.yaml: QHD colour, 512x424 depth, two people): the figures behind
// RecorderOptions' levels (docs/renderer.md, "Writing files").
//
// BM_Encode/<file>/<level>/<strategy>: one file written (encode + atomic write to a temp folder);
// counters bytes (the file's size) and ms per file on the CPU column. Strategy (PNG files only):
// 0 zlib's default, 1 Huffman only, 2 RLE (core::io::PngStrategy); the recorder's choice per file
// kind is kColourPngStrategy / kRunsPngStrategy.
// BM_RecordCapture/<writer threads>: a whole capture as `mvskel render` writes it, 8 files, with
// the recorder's default levels; with threads > 1 the rate is that of the pool.
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/sim/io/image_io.hpp"
#include "mvskel/sim/io/recorder.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"

namespace mvskel::sim::io {
namespace {

namespace fs = std::filesystem;

const SimulatedCapture& capture() {
  static const SimulatedCapture c = [] {
    const scene::Scene scene = scene::load_scene(fs::path(MVSKEL_SOURCE_DIR) / "scenes" / "default.yaml");
    SimulatorOptions o;
    o.threads = 1;
    Simulator sim(scene, o);
    SimulatedCapture out;
    for (int i = 0; i < 40; ++i) sim.next(out);  // a capture with both people in view
    return out;
  }();
  return c;
}

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / "mvskel_bench_recorder";
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

enum FileKind { kDepthExr, kRegisteredExr, kColourPng, kDepthMmPng, kLabelsPng };
const char* kNames[] = {"depth.exr", "registered.exr", "colour.png", "depth_mm.png", "4 labels.png"};

void BM_Encode(benchmark::State& state) {
  const auto kind = static_cast<FileKind>(state.range(0));
  const int level = static_cast<int>(state.range(1));
  const auto strategy = static_cast<core::io::PngStrategy>(state.range(2));
  const SimulatedCapture& c = capture();
  const fs::path f = scratch() / (kind <= kRegisteredExr ? "file.exr" : "file.png");
  const cv::Mat mm = depth_to_mm16(c.frame.depth_m);
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    switch (kind) {
      case kDepthExr: write_depth_exr(f, c.frame.depth_m, level); break;
      case kRegisteredExr: write_depth_exr(f, c.frame.registered_depth_m, level); break;
      case kColourPng: core::io::write_png(f, c.frame.colour_bgr, level, strategy); break;
      case kDepthMmPng: core::io::write_png(f, mm, level, strategy); break;
      case kLabelsPng:
        bytes = 0;
        for (const cv::Mat* m : {&c.truth.instance_colour, &c.truth.part_colour, &c.depth_instance, &c.depth_part}) {
          core::io::write_png(f, *m, level, strategy);
          bytes += fs::file_size(f);
        }
        break;
    }
    if (kind != kLabelsPng) bytes = fs::file_size(f);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.SetLabel(kNames[kind]);
}
BENCHMARK(BM_Encode)->ArgsProduct({{kDepthExr, kRegisteredExr}, {1, 3, 6}, {0}})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_Encode)->ArgsProduct({{kColourPng, kDepthMmPng, kLabelsPng}, {1, 3, 6}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_RecordCapture(benchmark::State& state) {
  const SimulatedCapture& c = capture();
  RecorderOptions o;
  o.writer_threads = static_cast<int>(state.range(0));
  std::int64_t n = 0;
  {
    Recorder rec(scratch() / "run", {"C0", "C1", "C2", "C3"}, {}, o);
    for (auto _ : state) {
      SimulatedCapture copy = c;
      copy.frame.frame_index = static_cast<std::uint64_t>(n++ % 50);
      rec.write(std::move(copy));
    }
    rec.flush();
  }
  state.counters["captures_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RecordCapture)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
}  // namespace mvskel::sim::io

BENCHMARK_MAIN();
