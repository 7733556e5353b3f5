#pragma once
// Parameter paths of sweep axes (`cameras[*].sensor.depth.axial_scale`, `detector.simulated.preset`,
// `people[0].motion.speed`) and their application to a scene's YAML tree.
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mvskel/core/error.hpp"

namespace mvskel::pipeline {

struct ParamStep {
  std::string key;
  enum class Index { None, All, One } index = Index::None;
  std::size_t position = 0;  // Index::One
};

// Splits a path into steps; a syntax error is an InputError at `mark`.
std::vector<ParamStep> parse_param_path(const std::string& path, const core::SourceMark& mark);

// Sets the node at `path` in `root` to a copy of `value`. Missing mappings on the way are created;
// a scalar on the way that has to become a mapping is read as a preset name (`sensor: kinect_v2`
// -> `sensor: {preset: kinect_v2, ...}`: the scene format's "string or mapping" forms). An index
// past the end of a sequence, or a step that needs a sequence or mapping where the scene has
// something else, is an InputError at `mark` naming the path.
void apply_param(YAML::Node root, const std::string& path, const YAML::Node& value, const core::SourceMark& mark);

// Keeps the first `count` entries of the scene's `cameras` list (C0 stays camera 0).
void apply_camera_count(YAML::Node root, std::size_t count, const core::SourceMark& mark);

// 16 hex digits of a 64-bit FNV-1a hash of `text`.
std::string hash_hex(std::string_view text);

}  // namespace mvskel::pipeline
