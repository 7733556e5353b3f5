// What writing a capture to files costs, per file type and encoding, on one real capture of the
// default scene (scenes/default.yaml: QHD colour, 512x424 depth, two people): the figures behind
// the recorder's choices (RecorderOptions, kColourPng / kDepthMmPng / kLabelPng; docs/renderer.md,
// "Writing files").
//
// BM_Encode/<file>/<level>/<strategy>/<filter>: one file written (encode + atomic write to a temp
// folder); counters bytes (the file's size) and ms per file on the CPU column. PNG files: level is
// zlib's, strategy 0 zlib's default, 1 Huffman only, 2 RLE (core::io::PngStrategy), filter 0 None,
// 1 Sub, 2 Up, 3 libpng's adaptive choice (core::io::PngFilter); -1 for both = the recorder's
// choice for that file kind. EXR files: the third number is the compression (0 none, 1 RLE, 2
// ZIP at that level: ExrCompression), the fourth unused.
// BM_RecordCapture/<writer threads>/<files>: a whole capture as `mvskel render` writes it, 8
// files, with the recorder's default levels and files = 0 Compact, 1 Fast (FileEncoding); with
// threads > 1 the rate is that of the pool.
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

enum FileKind { kDepthExrFile, kRegisteredExrFile, kColourPngFile, kDepthMmPngFile, kLabelPngFiles };
const char* kNames[] = {"depth.exr", "registered.exr", "colour.png", "depth_mm.png", "4 labels.png"};

// The recorder's PNG encoding of each file kind, or the benchmark's arguments where they are >= 0.
PngEncoding png_encoding(FileKind kind, std::int64_t strategy, std::int64_t filter) {
  PngEncoding e = kind == kColourPngFile ? kColourPng : kind == kDepthMmPngFile ? kDepthMmPng : kLabelPng;
  if (strategy >= 0) e.strategy = static_cast<core::io::PngStrategy>(strategy);
  if (filter >= 0) e.filter = static_cast<core::io::PngFilter>(filter);
  return e;
}

void BM_Encode(benchmark::State& state) {
  const auto kind = static_cast<FileKind>(state.range(0));
  const int level = static_cast<int>(state.range(1));
  const auto exr = static_cast<ExrCompression>(state.range(2));
  const PngEncoding png = png_encoding(kind, state.range(2), state.range(3));
  const SimulatedCapture& c = capture();
  const fs::path f = scratch() / (kind <= kRegisteredExrFile ? "file.exr" : "file.png");
  const cv::Mat mm = depth_to_mm16(c.frame.depth_m);
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    switch (kind) {
      case kDepthExrFile: write_depth_exr(f, c.frame.depth_m, level, exr); break;
      case kRegisteredExrFile: write_depth_exr(f, c.frame.registered_depth_m, level, exr); break;
      case kColourPngFile: core::io::write_png(f, c.frame.colour_bgr, level, png.strategy, png.filter); break;
      case kDepthMmPngFile: core::io::write_png(f, mm, level, png.strategy, png.filter); break;
      case kLabelPngFiles:
        bytes = 0;
        for (const cv::Mat* m : {&c.truth.instance_colour, &c.truth.part_colour, &c.depth_instance, &c.depth_part}) {
          core::io::write_png(f, *m, level, png.strategy, png.filter);
          bytes += fs::file_size(f);
        }
        break;
    }
    if (kind != kLabelPngFiles) bytes = fs::file_size(f);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.SetLabel(kNames[kind]);
}
// EXR: each compression at level 1, ZIP also at 3 and 6.
BENCHMARK(BM_Encode)->ArgsProduct({{kDepthExrFile, kRegisteredExrFile}, {1}, {0, 1, 2}, {0}})
    ->ArgsProduct({{kDepthExrFile, kRegisteredExrFile}, {3, 6}, {2}, {0}})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
// PNG: every strategy and filter at level 1; the recorder's choice at levels 0, 3 and 6.
BENCHMARK(BM_Encode)->ArgsProduct({{kColourPngFile, kDepthMmPngFile, kLabelPngFiles}, {1}, {0, 1, 2}, {0, 1, 2, 3}})
    ->ArgsProduct({{kColourPngFile, kDepthMmPngFile, kLabelPngFiles}, {0, 3, 6}, {-1}, {-1}})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_RecordCapture(benchmark::State& state) {
  const SimulatedCapture& c = capture();
  RecorderOptions o;
  o.writer_threads = static_cast<int>(state.range(0));
  o.files = static_cast<FileEncoding>(state.range(1));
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
BENCHMARK(BM_RecordCapture)->ArgsProduct({{1, 2}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
}  // namespace mvskel::sim::io

BENCHMARK_MAIN();
