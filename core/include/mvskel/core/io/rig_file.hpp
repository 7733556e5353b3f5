#pragma once
// The rig file: an OpenCV FileStorage YAML listing the cameras of a network by name with their
// colour camera's pose in the world (T_world_colour, the paper's T_C^W) and, optionally, its
// intrinsics. `mvskel fuse --rig` reads it; docs/formats.md shows an example.
#include <filesystem>

#include "mvskel/core/rig.hpp"

namespace mvskel::core::io {

// Writes names, T_world_colour and the colour intrinsics (width, height, K, distortion) of every
// camera; atomically (temp file + rename).
void write_rig_file(const std::filesystem::path& file, const CameraRig& rig);

// Reads a rig file. name and T_world_colour are required per camera; colour intrinsics are read
// when present (otherwise that camera's calibration is the Kinect v2 QHD preset). Duplicate names,
// a non-rigid T_world_colour or a malformed file are an InputError naming the file and camera.
CameraRig read_rig_file(const std::filesystem::path& file);

}  // namespace mvskel::core::io
