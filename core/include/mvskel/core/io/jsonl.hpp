#pragma once
// JSON-lines files of the tracker (docs/formats.md): detections (the detector's output, the fusion
// node's input) and tracks (the fusion node's output). One JSON object per line; readers are
// strict (unknown or missing fields, wrong types are an InputError naming file:line and field).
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

// One line of a tracks file: the tracks at stamp_s. Written after applying the detection of
// (camera_index, frame_index), or on a fixed output grid, then camera_index = -1, frame_index = 0.
struct TrackFrame {
  double stamp_s = 0.0;
  int camera_index = -1;
  std::uint64_t frame_index = 0;
  std::vector<TrackEstimate> tracks;
};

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
