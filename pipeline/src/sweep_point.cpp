// One grid point's scene: the base scene's YAML with the point's values applied, loaded strictly.
#include "mvskel/pipeline/sweep_point.hpp"

#include <optional>

#include "mvskel/core/yaml/reader.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"
#include "sweep_path.hpp"

namespace mvskel::pipeline {
namespace {

// Which axis values to apply: one entry per axis, nullopt = leave the base scene's value.
using Selection = std::vector<std::optional<std::size_t>>;

// yaml-cpp's emitter drops the quotes of a quoted scalar ("30" would come back as the number 30,
// which the strict loader rejects in the original): re-quote every scalar that was quoted.
void emit_exact(YAML::Emitter& out, const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      out << YAML::BeginMap;
      for (const auto& kv : n) {
        out << YAML::Key;
        emit_exact(out, kv.first);
        out << YAML::Value;
        emit_exact(out, kv.second);
      }
      out << YAML::EndMap;
      break;
    case YAML::NodeType::Sequence:
      out << YAML::BeginSeq;
      for (const auto& e : n) emit_exact(out, e);
      out << YAML::EndSeq;
      break;
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!") out << YAML::DoubleQuoted;
      out << n.Scalar();
      break;
    default:
      out << YAML::Null;
  }
}

std::string patch(const SweepSpec& spec, const Selection& selection, int seed_index) {
  YAML::Node root = core::yaml::parse_document(spec.base_text, spec.base_scene.string());
  if (!root.IsMap())
    throw core::InputError(core::SourceMark{spec.base_scene.string(), 1, 1}, "a scene must be a mapping");
  if (spec.duration.IsDefined() && !spec.duration.IsNull()) root["duration_s"] = YAML::Clone(spec.duration);
  if (spec.backend) root["detector"]["backend"] = *spec.backend;
  if (seed_index >= 0) root["seed"] = spec.seeds.at(static_cast<std::size_t>(seed_index));
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    if (!selection[a]) continue;
    const SweepAxis& axis = spec.axes[a];
    const std::size_t v = *selection[a];
    if (axis.camera_count)
      apply_camera_count(root, axis.values[v].as<std::size_t>(), axis.value_marks[v]);
    else
      apply_param(root, axis.path, axis.values[v], axis.mark);
  }
  YAML::Emitter out;
  emit_exact(out, root);
  return std::string(out.c_str()) + "\n";
}

Selection all_of(const SweepPoint& point) {
  Selection s;
  for (const std::size_t v : point.value_index) s.emplace_back(v);
  return s;
}

std::string value_text(const YAML::Node& value) {
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

// The loader and the tracker's parsers on a patched text; `label` names the source.
sim::scene::Scene load_patched(const std::string& text, const std::string& label, const SweepSpec& spec) {
  sim::scene::Scene scene = sim::scene::parse_scene(text, label, spec.base_scene.parent_path());
  // The scene loader keeps detector/tracker as YAML nodes: check them here too, before any run.
  detector_settings(scene);
  fusion_settings(scene);
  // Keep the base scene's name in results (bench names runs by the scene file's stem).
  scene.path = spec.base_scene;
  return scene;
}

std::string point_summary(const SweepSpec& spec, const SweepPoint& point) {
  std::string s;
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    s += (a ? ", " : "") + spec.axes[a].name + " = " + value_text(spec.axes[a].values[point.value_index[a]]);
  if (point.seed_index >= 0) s += ", seed " + std::to_string(spec.seeds[static_cast<std::size_t>(point.seed_index)]);
  return s;
}

nlohmann::json json_of(const YAML::Node& v) {
  if (!v.IsScalar()) return value_text(v);
  const std::string s = v.Scalar();
  if (v.Tag() != "!") {  // unquoted: a number or bool where it reads as one
    if (s == "true") return true;
    if (s == "false") return false;
    try {
      std::size_t used = 0;
      const long long i = std::stoll(s, &used);
      if (used == s.size()) return i;
      const double d = std::stod(s, &used);
      if (used == s.size()) return d;
    } catch (const std::exception&) {
    }
  }
  return s;
}

}  // namespace

std::string patched_scene_text(const SweepSpec& spec, const SweepPoint& point) {
  return patch(spec, all_of(point), point.seed_index);
}

sim::scene::Scene load_point_scene(const SweepSpec& spec, const SweepPoint& point) {
  const std::string label = spec.base_scene.string() + " [sweep run " + point.run_id + "]";
  const std::string text = patched_scene_text(spec, point);
  try {
    return load_patched(text, label, spec);
  } catch (const core::InputError& e) {
    throw core::InputError(core::SourceMark{spec.file.string(), spec.axes.front().mark.line, 0},
                     "grid point " + std::to_string(point.index) + " (" + point_summary(spec, point) +
                         "): the scene rejects it: " + e.message());
  }
}

void validate_sweep(const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  // The base scene with the sweep's own overrides (duration, backend, first seed).
  const int first_seed = spec.seeds.empty() ? -1 : 0;
  try {
    load_patched(patch(spec, Selection(spec.axes.size()), first_seed), spec.base_scene.string(), spec);
  } catch (const core::InputError& e) {
    throw core::InputError(core::SourceMark{spec.file.string(), 1, 1},
                     "the base scene with the sweep's duration_s / backend / seeds fails to load: " +
                         std::string(e.what()));
  }
  // Each value alone, so that a rejection names the value that caused it.
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const SweepAxis& axis = spec.axes[a];
    for (std::size_t v = 0; v < axis.values.size(); ++v) {
      Selection only(spec.axes.size());
      only[a] = v;
      const std::string text = patch(spec, only, first_seed);
      try {
        load_patched(text, spec.base_scene.string() + " [sweep]", spec);
      } catch (const core::InputError& e) {
        // An unknown key is the path's fault (it names no field of the scene format), anything
        // else the value's.
        if (!axis.camera_count && e.message().find("unknown key") != std::string::npos)
          throw core::InputError(axis.mark,
                                 "path '" + axis.path + "' is not a field of the scene format: " + e.message());
        const std::string what = axis.camera_count ? "camera_count" : "path '" + axis.path + "'";
        throw core::InputError(axis.value_marks[v], what + ", value " + value_text(axis.values[v]) +
                                                  ": the scene rejects it: " + e.message());
      }
    }
  }
  // Combinations (e.g. min_range_m above another axis' max_range_m).
  for (const SweepPoint& p : points) load_point_scene(spec, p);
}

nlohmann::json point_parameters(const SweepSpec& spec, const SweepPoint& point) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t a = 0; a < spec.axes.size(); ++a) j[spec.axes[a].name] = json_of(spec.axes[a].values[point.value_index[a]]);
  if (point.seed_index >= 0) j["seed"] = spec.seeds[static_cast<std::size_t>(point.seed_index)];
  return j;
}

std::string point_fingerprint(const SweepSpec& spec, const SweepPoint& point) {
  // The patched text says everything that the run reads, except where its relative paths point.
  return hash_hex(std::filesystem::absolute(spec.base_scene).lexically_normal().string() + "\n" +
                  patched_scene_text(spec, point));
}

}  // namespace mvskel::pipeline
