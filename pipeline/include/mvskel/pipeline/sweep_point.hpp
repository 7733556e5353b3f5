#pragma once
// One point of a sweep's grid (sweep_file.hpp) as a scene: the base scene's text with the point's
// values patched in, loaded and checked by the normal strict loaders.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mvskel/pipeline/sweep_file.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::pipeline {

// The base scene's YAML text with the point's values (and the sweep's duration / backend / seed
// overrides) applied. A path that cannot be applied to the scene (an index past the end, a
// sequence where a mapping is needed) is an InputError at the axis' mark in the sweep file.
std::string patched_scene_text(const SweepSpec& spec, const SweepPoint& point);

// Loads the patched scene through sim::parse_scene and checks its detector / tracker sections with
// the tracker's parsers. A rejection becomes an InputError at the sweep file's mark of the
// offending axis value, naming the path, the value and the loader's message.
sim::scene::Scene load_point_scene(const SweepSpec& spec, const SweepPoint& point);

// Checks every axis value alone, then every grid point, before any run starts.
void validate_sweep(const SweepSpec& spec, const std::vector<SweepPoint>& points);

// The parameters of a point as JSON {axis name: value, ..., "seed": s} and a fingerprint of
// everything that determines its result (the patched scene text); a stored result is reused only
// when both match.
nlohmann::json point_parameters(const SweepSpec& spec, const SweepPoint& point);
std::string point_fingerprint(const SweepSpec& spec, const SweepPoint& point);

}  // namespace mvskel::pipeline
