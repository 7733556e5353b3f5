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
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/sim/capture.hpp"

namespace mvskel::sim::io {

struct RecorderOptions {
  bool jpeg_colour = false;  // JPEG (quality 95) instead of PNG for colour images
  bool labels = true;
  bool registered = true;
  bool depth_png = true;
};

class Recorder {
 public:
  // `cameras`: the names, in camera-index order. `scene_info` goes into the manifest as is.
  Recorder(std::filesystem::path dir, std::vector<std::string> cameras, nlohmann::json scene_info,
           RecorderOptions options = {});
  void write(const SimulatedCapture& capture);
  // Writes the manifest (atomically) with the counts; call once at the end.
  void finish();
  std::size_t written() const { return written_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> cameras_;
  nlohmann::json scene_info_;
  RecorderOptions options_;
  std::ofstream frames_index_;
  std::ofstream truth_lines_;
  std::vector<std::size_t> per_camera_;
  std::size_t written_ = 0;
};

// Reading a rendered folder back (for `mvskel detect DIR`): the captures listed in frames.jsonl.
struct RecordedCaptureEntry {
  int camera_index = -1;
  std::string camera_name;
  std::uint64_t frame_index = 0;
  double stamp_s = 0, colour_stamp_s = 0;
  std::filesystem::path colour, depth, registered, colour_instance, colour_part;
};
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
  core::FrameTruth next(const RecordedCaptureEntry& entry);

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  int line_no_ = 0;
};

}  // namespace mvskel::sim::io
