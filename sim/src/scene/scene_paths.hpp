#pragma once
// Paths inside scene files: relative to the scene file's folder; `assimp:` prefix = the
// assimp-testmodels folder (MVSKEL_ASSIMP_MODELS_DIR); absolute paths as they are. A path that
// does not exist is an error at the value that names it.
#include <filesystem>

#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::sim::scene {

enum class PathKind { File, Directory };

// Resolves the string in `value` and checks that it exists as `kind`.
std::filesystem::path resolve_input_path(const core::yaml::Value& value, const std::filesystem::path& base_dir,
                                         PathKind kind);
// The same for a path string without a YAML value (defaults such as the human mesh).
std::filesystem::path resolve_path_text(const std::string& text, const std::filesystem::path& base_dir);

}  // namespace mvskel::sim::scene
