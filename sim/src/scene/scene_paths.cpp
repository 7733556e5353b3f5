#include "scene/scene_paths.hpp"

#include <system_error>

namespace mvskel::sim::scene {

namespace {
constexpr std::string_view kAssimpPrefix = "assimp:";
}  // namespace

std::filesystem::path resolve_path_text(const std::string& text, const std::filesystem::path& base_dir) {
  std::filesystem::path p;
  if (std::string_view(text).starts_with(kAssimpPrefix))
    p = std::filesystem::path(MVSKEL_ASSIMP_MODELS_DIR) / text.substr(kAssimpPrefix.size());
  else if (std::filesystem::path(text).is_absolute())
    p = text;
  else
    p = base_dir / text;
  return p.lexically_normal();
}

std::filesystem::path resolve_input_path(const core::yaml::Value& value, const std::filesystem::path& base_dir,
                                         PathKind kind) {
  const std::string text = value.as_string();
  if (text.empty()) value.fail("empty path");
  const std::filesystem::path p = resolve_path_text(text, base_dir);
  std::error_code ec;
  const bool ok = kind == PathKind::File ? std::filesystem::is_regular_file(p, ec) : std::filesystem::is_directory(p, ec);
  if (!ok) {
    const bool exists = std::filesystem::exists(p, ec);
    const std::string what = kind == PathKind::File ? "file" : "directory";
    std::string hint;
    if (std::string_view(text).starts_with(kAssimpPrefix))
      hint = " ('assimp:' is " MVSKEL_ASSIMP_MODELS_DIR ", from the assimp-testmodels package)";
    else if (!std::filesystem::path(text).is_absolute())
      hint = " (relative paths start at the scene file's folder)";
    value.fail(exists ? p.string() + " is not a " + what : what + " not found: " + p.string() + hint);
  }
  return p;
}

}  // namespace mvskel::sim::scene
