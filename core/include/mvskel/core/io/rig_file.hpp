#pragma once
// The rig file: an OpenCV FileStorage YAML listing the cameras of a network by name with their
// colour camera's pose in the world (T_world_colour, the paper's T_C^W) and, optionally, its
// intrinsics. `mvskel fuse --rig` reads it; docs/formats.md shows an example.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "mvskel/core/rig.hpp"

namespace mvskel::core::io {

// The rule for the names of cameras (and of a scene's people): they name folders of a rendered run
// (DIR/<camera>/colour/...) and entries of `--cameras a,b` lists, so 1 to 64 bytes of letters,
// digits, '_', '-' and '.', and neither "." nor "..". What is wrong with `name`, or nothing.
inline constexpr std::size_t kMaxNameBytes = 64;
std::optional<std::string> name_problem(std::string_view name);

// Writes names, T_world_colour and the colour intrinsics (width, height, K, distortion) of every
// camera; atomically (temp file + rename).
void write_rig_file(const std::filesystem::path& file, const CameraRig& rig);

// Reads a rig file. name and T_world_colour are required per camera; colour intrinsics are read
// when present (otherwise that camera's calibration is the Kinect v2 QHD preset). Duplicate names
// or ones name_problem() refuses, a non-rigid or non-finite T_world_colour, a camera farther than
// 10 km from the world origin, non-finite intrinsics or a malformed file are an InputError naming
// the file and camera.
CameraRig read_rig_file(const std::filesystem::path& file);

}  // namespace mvskel::core::io
