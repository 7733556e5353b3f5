#pragma once
// Whole-file reading for the text inputs (scene, rig map, sweep and landmark files, JSON records).
#include <filesystem>
#include <optional>
#include <string>

namespace mvskel::core::io {

// The file's bytes, as they are; nullopt when it cannot be opened. Callers turn nullopt into an
// InputError in their own words (which file, what it was for).
std::optional<std::string> read_file(const std::filesystem::path& path);

}  // namespace mvskel::core::io
