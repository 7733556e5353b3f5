#pragma once
// One entry of `people:` (docs/scene-format.md).
#include <filesystem>

#include "mvskel/core/yaml/reader.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim::scene {

// `id` is the person's index in the file (ground-truth id); it also picks the default clothes.
humans::PersonSpec parse_person(const core::yaml::Value& value, int id, const Room& room,
                                const std::filesystem::path& base_dir);

// The default clothes of person `id`: distinct shirt/trousers colours so that people can be told
// apart in images (the palette repeats after eight people).
humans::Appearance default_appearance(int id);

}  // namespace mvskel::sim::scene
