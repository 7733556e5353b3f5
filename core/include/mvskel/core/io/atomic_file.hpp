#pragma once
// The one way mvskel writes an output file: to a temporary name in the target's folder, renamed
// over the target only once complete, so an interrupted or failing run never leaves a
// half-written file where a reader expects a finished one, and the previous file stays until the
// new one is whole. Every writer of the project (reports, plots, images, EXR depth, calibration
// and rig files, JSON lines) goes through this header.
//
// Failures (a folder that cannot be created, a full disk, a file in the way) are an InputError
// naming the target file: they are the user's to fix. The target's parent folders are created.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

#include <opencv2/core/mat.hpp>

namespace mvskel::core::io {

// Writes `bytes` to `path`.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// Runs `writer` on a binary stream to the temporary file. If the writer throws, the temporary is
// removed, `path` is left as it was and the exception propagates.
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer);

// Calls `write(tmp_path)` to produce the file under a temporary name, then renames it to `path`.
// For writers that want a file name (OpenEXR). If `write` throws or leaves no file, the temporary
// is removed and the exception propagates.
void write_via_temp(const std::filesystem::path& path,
                    const std::function<void(const std::filesystem::path& tmp_path)>& write);

// A file written line by line over a long run (detections, tracks) and renamed into place by
// commit(); destroyed uncommitted (an error, an interrupt), its temporary is removed and `path` is
// left as it was.
class AtomicLineWriter {
 public:
  explicit AtomicLineWriter(const std::filesystem::path& path);
  ~AtomicLineWriter();
  AtomicLineWriter(const AtomicLineWriter&) = delete;
  AtomicLineWriter& operator=(const AtomicLineWriter&) = delete;

  void write_line(std::string_view line);  // appends line + '\n'
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// zlib's match-finding strategy for a PNG. PNG is lossless whatever the strategy: it changes
// size and time, never a pixel.
//  Default      zlib's LZ77 + Huffman coding.
//  HuffmanOnly  no LZ77: for images with sensor noise, where LZ77 finds few repeats (a simulated
//               Kinect colour frame).
//  Rle          matches at distance one only: for label and depth images made of long runs.
// Figures: build/bench/bench_recorder, BM_Encode (docs/renderer.md, "Writing files").
enum class PngStrategy { Default, HuffmanOnly, Rle };

// The filter applied to every row before zlib (ISO/IEC 15948, 9.2): None, Sub (the difference
// to the pixel on the left), Up (to the pixel above), or Adaptive: libpng's choice per row of the
// five filters by the smallest sum of absolute differences, which runs all five on every row
// (about half the CPU of a level-1 colour frame, for 3 % less size). Lossless whatever the filter.
enum class PngFilter { None, Sub, Up, Adaptive };

// Image files with fixed settings so the same pixels give the same bytes. PNG through libpng: 8-
// or 16-bit, 1, 3 (BGR) or 4 (BGRA) channels; `compression` is zlib's level 0-9 (0 stores the
// rows uncompressed; higher: smaller and slower). JPEG through OpenCV. Empty images, other types
// or ones the encoder refuses are an InputError naming the file; a level outside 0-9 is
// std::invalid_argument.
void write_png(const std::filesystem::path& path, const cv::Mat& image, int compression = 3,
               PngStrategy strategy = PngStrategy::Default, PngFilter filter = PngFilter::Adaptive);
void write_jpeg(const std::filesystem::path& path, const cv::Mat& bgr, int quality = 95);

// The temporary name the writers above use for `path`: hidden, unique per process and call, in
// the target's folder (so the final rename stays on one file system), with the target's extension
// (for encoders that choose the format by extension).
std::filesystem::path atomic_temp_path(const std::filesystem::path& path);

// Every temporary the writers above hold open is listed, process-wide, until it is renamed into
// place or removed. A process ended by a signal runs no destructors, so its signal handler calls
// remove_pending_temporaries(), which unlinks the listed ones: only atomics and unlink(2), both
// async-signal-safe (POSIX.1-2017, 2.4.3). Up to 256 temporaries at once are listed (the program's
// writers hold a handful); one past that, or a name longer than 4095 bytes, is still removed on
// any error, only not from a signal handler.
void remove_pending_temporaries() noexcept;
// How many temporaries are listed now (tests).
std::size_t pending_temporaries() noexcept;

}  // namespace mvskel::core::io
