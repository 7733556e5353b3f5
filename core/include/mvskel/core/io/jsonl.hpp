#pragma once
// JSON-lines files of the tracker (docs/formats.md): detections (the detector's output, the fusion
// node's input) and tracks (the fusion node's output). One JSON object per line; readers are
// strict: unknown, missing or repeated fields, wrong types, numbers no sensor can produce and lines
// past the limits below are an InputError naming file:line and the field.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/core/track.hpp"

namespace mvskel::core::io {

// What the readers accept (docs/formats.md, "Limits"). They bound the memory one line can take
// (a parsed line needs about six times its text) and keep out values no Kinect network produces.
struct JsonlLimits {
  // One detection holds the people one camera sees in one frame: the CNN backends report at most
  // 96 (tracker/detector/cnn); the simulated one a scene's people (at most 256) and its false
  // positives (Poisson, mean at most 20). A written skeleton is about 2.7 kB.
  static constexpr std::size_t kMaxSkeletonsPerDetection = 512;
  static constexpr std::size_t kMaxDetectionLineBytes = 2u << 20;  // 2 MiB
  // One tracks line holds every live track: the fusion's max_tracks is at most 10000
  // (tracker/fusion/fusion_settings), and a written track is at most about 6 kB.
  static constexpr std::size_t kMaxTracksPerLine = 10000;
  static constexpr std::size_t kMaxTrackLineBytes = 64u << 20;  // 64 MiB
  // A camera-frame point: a Kinect v2 measures depth to 4.5 m (8 m unreliably); a lifted joint
  // farther than 100 m from its camera, or behind it, is a corrupt value.
  static constexpr double kMaxCameraDistance_m = 100.0;
  // World-frame points and ground-plane centroids: a building or a campus, not a planet.
  static constexpr double kMaxWorldDistance_m = 10000.0;
  static constexpr double kMaxSpeed_mps = 1000.0;
  static constexpr double kMaxVariance_m2 = 1e8;  // (10 km)^2
  static constexpr double kMaxPixel_px = 1e5;     // |u|, |v|: ten times the widest camera image
  // Stamps: seconds from the scene start, or a Unix time (1.7e9 s in 2024) on a real network.
  static constexpr double kMaxStamp_s = 1e10;
};

// One line of a tracks file: the tracks at stamp_s. Written after applying the detection of
// (camera_index, frame_index), or on a fixed output grid, then camera_index = -1, frame_index = 0.
struct TrackFrame {
  double stamp_s = 0.0;
  int camera_index = -1;
  std::uint64_t frame_index = 0;
  std::vector<TrackEstimate> tracks;
};

// Parses one line of a JSON-lines file, strictly: a syntax error, a number past a double's range
// (1e999) or a key that appears twice in one object (nlohmann::json would keep the last silently)
// is an InputError at `where` naming the field. Every JSON-lines reader of the project parses
// through it.
nlohmann::json parse_json_line(const std::string& line, const SourceMark& where);

// One line of text (no newline). Numbers are written in the shortest form that reads back to the
// same double, so write -> read -> write is byte-identical.
std::string format_detection_line(const Detection& detection);
Detection parse_detection_line(const std::string& line, const SourceMark& where);
std::string format_track_line(const TrackFrame& frame);
TrackFrame parse_track_line(const std::string& line, const SourceMark& where);

// Reads a detections file line by line, calling `sink` for each with its file:line (blank lines
// are skipped), so a caller's own checks can name the line too.
void for_each_detection(const std::filesystem::path& file,
                        const std::function<void(Detection&&, const SourceMark&)>& sink);
std::vector<Detection> read_detections(const std::filesystem::path& file);
std::vector<TrackFrame> read_tracks(const std::filesystem::path& file);

// Atomic writes (atomic_file.hpp).
void write_detections(const std::filesystem::path& file, const std::vector<Detection>& detections);
void write_tracks(const std::filesystem::path& file, const std::vector<TrackFrame>& frames);

}  // namespace mvskel::core::io
