#pragma once
// Writes a simulated run to a folder (docs/formats.md, "Rendered folders"):
//   manifest.json                      scene, cameras, counts; written last (complete: true)
//   frames.jsonl                       one line per capture: camera, frame index, stamps, files
//   ground_truth.jsonl                 one line per capture (sim/truth_jsonl.hpp)
//   <camera>/colour/NNNNNN.png|jpg     colour image
//   <camera>/depth/NNNNNN.exr          measured depth, float32 metres
//   <camera>/depth_mm/NNNNNN.png       measured depth, 16-bit millimetres (Kinect convention)
//   <camera>/registered/NNNNNN.exr     depth registered into the colour camera, float32 metres
//   <camera>/labels/NNNNNN_{colour,depth}_{instance,part}.png
// Every file is written atomically and a capture's line is appended to frames.jsonl only after all
// its files exist, so an interrupted run leaves no half-written frame: a reader trusts the index.
//
// Encoding (PNG, zip EXR) costs more CPU than simulating a capture, so writer threads encode
// captures while the caller simulates the next ones; the index lines are appended in the order
// write() was called, and every file's bytes depend only on the capture, so a folder is
// byte-identical whatever the thread count.
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/sim/capture.hpp"

namespace mvskel::sim::io {

// How each kind of PNG the recorder writes is encoded (core/io/atomic_file.hpp), chosen by
// bench_recorder's BM_Encode (docs/renderer.md, "Writing files"): colour frames carry sensor noise,
// which LZ77 finds few repeats in; millimetre and label images are long runs, and label images
// repeat the row above. A single fixed filter, not libpng's adaptive one, which costs about as
// much CPU again as zlib on these images.
struct PngEncoding {
  core::io::PngStrategy strategy;
  core::io::PngFilter filter;
};
inline constexpr PngEncoding kColourPng{core::io::PngStrategy::HuffmanOnly, core::io::PngFilter::Sub};
inline constexpr PngEncoding kDepthMmPng{core::io::PngStrategy::Rle, core::io::PngFilter::Sub};
inline constexpr PngEncoding kLabelPng{core::io::PngStrategy::Rle, core::io::PngFilter::Up};

// What the recorder trades between folder size and encoding CPU; every choice is lossless, so the
// values read back are the same either way.
//  Compact  zlib at png_level / exr_zip_level for every file.
//  Fast     the colour PNG stored without compression (zlib level 0) and the depth EXRs
//           run-length coded: the two kinds whose compression is most of the CPU; the millimetre
//           and label PNGs, cheap to compress and 50 times smaller for it, as Compact.
enum class FileEncoding { Compact, Fast };

struct RecorderOptions {
  bool jpeg_colour = false;  // JPEG (quality 95) instead of PNG for colour images
  bool labels = true;
  bool registered = true;
  bool depth_png = true;
  FileEncoding files = FileEncoding::Compact;
  // zlib levels (0-9) of the PNG and of the EXR files' ZIP blocks: docs/renderer.md measures each
  // file type's encoding time and size against the level; 1 keeps encoding below the simulator's
  // own cost per capture at a few percent more bytes than 6.
  int png_level = 1;
  int exr_zip_level = 1;
  // Threads encoding captures (0: one per core; 1: encode on the caller's thread in write()).
  int writer_threads = 0;
};

class Recorder {
 public:
  // `cameras`: the names, in camera-index order. `scene_info` goes into the manifest as is.
  // Throws InputError when the folder's files cannot be created, std::invalid_argument for a
  // compression level outside 0-9 or writer_threads < 0.
  Recorder(std::filesystem::path dir, std::vector<std::string> cameras, nlohmann::json scene_info,
           RecorderOptions options = {});
  // Waits for the captures being encoded (their lines are appended), without a manifest.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Queues the capture for encoding (moved from; blocks while 2 per writer thread are queued).
  // Rethrows a writer's failure (InputError or std::runtime_error: a file could not be written) here or in
  // flush() / finish(); std::invalid_argument for a camera index outside `cameras`.
  void write(SimulatedCapture&& capture);
  void write(const SimulatedCapture& capture) { write(SimulatedCapture(capture)); }
  // Blocks until every queued capture's files exist and its lines are appended.
  void flush();
  // flush(), then writes the manifest (atomically) with the counts; call once at the end.
  void finish();
  // Captures whose files and lines are complete.
  std::size_t written() const;

 private:
  struct Job {
    std::size_t sequence = 0;
    SimulatedCapture capture;
  };
  struct Encoded {
    std::string truth_line, index_line;
    int camera_index = 0;
  };
  Encoded encode(const SimulatedCapture& capture) const;
  void commit(std::size_t sequence, Encoded encoded);  // appends in sequence order; mutex held
  void writer_loop();
  void stop_writers();

  std::filesystem::path dir_;
  std::vector<std::string> cameras_;
  nlohmann::json scene_info_;
  RecorderOptions options_;
  std::ofstream frames_index_;
  std::ofstream truth_lines_;
  std::vector<std::size_t> per_camera_;
  std::size_t written_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<std::pair<std::size_t, Encoded>> done_;  // encoded ahead of an earlier capture
  std::size_t submitted_ = 0, in_flight_ = 0;
  std::exception_ptr error_;
  bool stopping_ = false;
  std::vector<std::thread> writers_;
};

// Reading a rendered folder back (for `mvskel detect DIR`): the captures listed in frames.jsonl.
struct RecordedCaptureEntry {
  int camera_index = -1;
  std::string camera_name;
  std::uint64_t frame_index = 0;
  double stamp_s = 0, colour_stamp_s = 0;
  std::filesystem::path colour, depth, registered, colour_instance, colour_part;
};
// The longest line the readers accept: a frames.jsonl record names a capture and its files (about
// 500 bytes); a ground_truth.jsonl record holds every person a camera sees (a scene has at most
// 256, at about 5 kB each). A longer line is an InputError, so a corrupt file cannot take the memory.
inline constexpr std::size_t kMaxFrameIndexLineBytes = 64u << 10;  // 64 KiB
inline constexpr std::size_t kMaxTruthLineBytes = 16u << 20;       // 16 MiB
// The entries of DIR/frames.jsonl in file order; a missing file, a line past the limit, a line
// that is not strict JSON (core::io::parse_json_line) or lacks a field is an InputError at file:line.
std::vector<RecordedCaptureEntry> read_frame_index(const std::filesystem::path& dir);
// Loads the images of one entry into a frame.
core::RgbdFrame load_recorded_frame(const RecordedCaptureEntry& entry);

// The ground truth of a rendered folder (ground_truth.jsonl), read line by line in step with the
// entries of frames.jsonl (the recorder writes both in the same order), with the colour label
// images the simulated detector needs (instance ids CV_16UC1, body parts CV_8UC1). A line whose
// camera or frame differs from the entry's, a missing line or label file, or a label image of the
// wrong type or size is an InputError naming the file (and line).
class RecordedTruthReader {
 public:
  explicit RecordedTruthReader(const std::filesystem::path& dir);
  ~RecordedTruthReader();
  RecordedTruthReader(RecordedTruthReader&&) noexcept;
  RecordedTruthReader& operator=(RecordedTruthReader&&) noexcept;
  core::FrameTruth next(const RecordedCaptureEntry& entry);

 private:
  std::filesystem::path file_;
  std::unique_ptr<core::io::LineReader> in_;
};

}  // namespace mvskel::sim::io
