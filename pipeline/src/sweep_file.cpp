// Reading a sweep file (docs/sweep.md) and expanding its grid.
#include "mvskel/pipeline/sweep_file.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "mvskel/core/io/read_file.hpp"
#include "mvskel/core/yaml/reader.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"
#include "sweep_path.hpp"

namespace mvskel::pipeline {
namespace {

std::string read_base_scene(const std::filesystem::path& file, const core::SourceMark& mark) {
  std::optional<std::string> text = core::io::read_file(file);
  if (!text) throw core::InputError(mark, "cannot read the base scene '" + file.string() + "'");
  return std::move(*text);
}

// FNV-1a, 64 bit: a stable hash for run ids (same parameters -> same id on every platform).
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

SweepAxis read_axis(const core::yaml::Value& v) {
  core::yaml::MapReader r = v.as_map({"name", "path", "values", "camera_count"});
  SweepAxis axis;
  const bool has_path = r.has("path");
  const bool has_count = r.has("camera_count");
  if (has_path == has_count) r.fail("an axis needs exactly one of 'path' (with 'values') or 'camera_count'");
  std::vector<core::yaml::Value> values;
  if (has_path) {
    const core::yaml::Value p = r.get("path");
    axis.path = p.as_string();
    axis.mark = p.mark();
    parse_param_path(axis.path, axis.mark);  // syntax only; the scene checks the rest
    if (!r.has("values")) r.fail("axis '" + axis.path + "': missing 'values'");
    const core::yaml::Value vs = r.get("values");
    if (!vs.is_sequence()) vs.fail("expected a list of values");
    values = vs.as_sequence();
    if (values.empty()) vs.fail("axis '" + axis.path + "': empty list of values");
  } else {
    if (r.has("values")) r.fail("a camera_count axis lists its counts in 'camera_count', not 'values'");
    const core::yaml::Value vs = r.get("camera_count");
    axis.camera_count = true;
    axis.mark = vs.mark();
    if (!vs.is_sequence()) vs.fail("expected a list of camera counts");
    values = vs.as_sequence();
    if (values.empty()) vs.fail("camera_count: empty list of values");
    for (const core::yaml::Value& c : values) c.as_integer(1, 1000);
  }
  for (const core::yaml::Value& value : values) {
    if (value.is_null()) value.fail("a value must not be empty (null)");
    axis.values.push_back(value.node());
    axis.value_marks.push_back(value.mark());
  }
  axis.name = r.find("name") ? r.get("name").as_string() : (axis.camera_count ? "camera_count" : axis.path);
  if (axis.name.empty()) r.fail("an axis name must not be empty");
  return axis;
}

}  // namespace

std::string hash_hex(std::string_view text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return buf;
}

const std::vector<std::string>& sweep_metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const char* figure : {"_mpjpe_mm", "_reproj_c0_px", "_pck100", "_coverage", "_coverage_2views"})
      for (const std::string m : eval::metrics::kMethods) n.push_back(m + figure);
    for (const char* k : {"mota", "idf1", "id_switches", "captures"}) n.emplace_back(k);
    return n;
  }();
  return names;
}

SweepSpec load_sweep(const std::filesystem::path& file) {
  const std::string label = file.string();
  const core::yaml::Value root(core::yaml::load_document(file), label, "");
  core::yaml::MapReader r = root.as_map({"scene", "duration_s", "backend", "seeds", "axes", "plots"});
  SweepSpec spec;
  spec.file = file;

  const core::yaml::Value scene = r.get("scene");
  const std::filesystem::path scene_path = scene.as_string();
  spec.base_scene = scene_path.is_absolute() ? scene_path : file.parent_path() / scene_path;
  if (!std::filesystem::is_regular_file(spec.base_scene))
    scene.fail("base scene '" + scene.as_string() + "' not found (looked for " + spec.base_scene.string() + ")");
  spec.base_text = read_base_scene(spec.base_scene, scene.mark());

  if (auto d = r.find("duration_s")) {
    d->as_number(core::yaml::Range::positive());  // the scene loader checks the upper bound
    spec.duration = d->node();
  }
  if (auto b = r.find("backend")) {
    b->as_choice({"simulated", "cnn"});
    spec.backend = b->as_string();
  }
  if (auto s = r.find("seeds")) {
    const std::vector<core::yaml::Value> seeds = s->as_sequence();
    if (seeds.empty()) s->fail("empty list of seeds (leave 'seeds' out to use the scene's seed)");
    std::set<std::uint64_t> seen;
    for (const core::yaml::Value& v : seeds) {
      const std::uint64_t seed = v.as_unsigned();
      if (!seen.insert(seed).second) v.fail("seed " + std::to_string(seed) + " is listed twice");
      spec.seeds.push_back(seed);
    }
  }

  const core::yaml::Value axes = r.get("axes");
  const std::vector<core::yaml::Value> axis_values = axes.as_sequence();
  if (axis_values.empty()) axes.fail("a sweep needs at least one axis");
  // The CSV's own columns are not axis names; one path is one axis (a second would overwrite it).
  std::set<std::string> names = {"run", "run_id", "seed"}, paths;
  for (const core::yaml::Value& a : axis_values) {
    spec.axes.push_back(read_axis(a));
    const SweepAxis& axis = spec.axes.back();
    if (!names.insert(axis.name).second)
      a.fail("axis name '" + axis.name + "' is taken (by another axis, or a column: run, run_id, seed)");
    if (!axis.camera_count && !paths.insert(axis.path).second)
      throw core::InputError(axis.mark, "path '" + axis.path + "' is already an axis");
    if (spec.axes.back().camera_count && spec.axes.size() > 1)
      for (std::size_t i = 0; i + 1 < spec.axes.size(); ++i)
        if (spec.axes[i].camera_count) a.fail("only one camera_count axis");
  }

  const std::vector<std::string>& metrics = sweep_metric_names();
  if (auto p = r.find("plots")) {
    for (const core::yaml::Value& m : p->as_sequence()) {
      m.as_choice(metrics);
      spec.plot_metrics.push_back(m.as_string());
    }
  } else {
    spec.plot_metrics = {"UKF_mpjpe_mm", "mota"};
  }
  return spec;
}

std::vector<SweepPoint> expand_grid(const SweepSpec& spec) {
  std::size_t total = std::max<std::size_t>(1, spec.seeds.size());
  for (const SweepAxis& a : spec.axes) total *= a.values.size();
  std::vector<SweepPoint> points;
  points.reserve(total);
  const std::size_t n_seeds = spec.seeds.size();
  for (std::size_t i = 0; i < total; ++i) {
    SweepPoint p;
    p.index = i;
    std::size_t rest = i;
    // Seeds vary fastest, then the last axis ... the first axis slowest (row-major).
    if (n_seeds > 0) {
      p.seed_index = static_cast<int>(rest % n_seeds);
      rest /= n_seeds;
    }
    p.value_index.assign(spec.axes.size(), 0);
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      p.value_index[a] = rest % spec.axes[a].values.size();
      rest /= spec.axes[a].values.size();
    }
    std::string key;
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      key += spec.axes[a].camera_count ? std::string("camera_count") : spec.axes[a].path;
      key += '=';
      key += YAML::Dump(spec.axes[a].values[p.value_index[a]]);
      key += '\n';
    }
    key += "seed=" + (p.seed_index < 0 ? std::string("scene") : std::to_string(spec.seeds[static_cast<std::size_t>(p.seed_index)]));
    p.run_id = hash_hex(key);
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace mvskel::pipeline
