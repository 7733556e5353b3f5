#pragma once
// Strict loading of scene files (docs/scene-format.md). Any unknown key, wrong type, value out of
// range, missing file, duplicate camera name, camera outside the room... is an InputError whose
// message reads `scene.yaml:LINE:COL: message`.
#include <filesystem>
#include <string>

#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim::scene {

// Loads and validates a scene file. Relative paths inside it are resolved against its folder;
// paths starting with `assimp:` against the assimp-testmodels folder (MVSKEL_ASSIMP_MODELS_DIR).
Scene load_scene(const std::filesystem::path& file);

// The same from text; `file_label` names the source in error messages and `base_dir` resolves
// relative paths.
Scene parse_scene(const std::string& yaml_text, const std::string& file_label,
                  const std::filesystem::path& base_dir);

}  // namespace mvskel::sim::scene
