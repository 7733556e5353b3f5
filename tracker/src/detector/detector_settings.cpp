// Strict parsing of the scene's `detector:` section with core's YAML reader: every error names
// file:line:col (1-based) of the offending node, its dotted key and the bad value. The simulated
// backend's limits come from detail::kSimDoubleFields & co., the lifter's from validate(), so
// that each limit is written once.
#include "mvskel/tracker/detector/detector_settings.hpp"

#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "detector/simulated_fields.hpp"
#include "fitted_calibration.hpp"
#include "joint_table.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/core/joints.hpp"
#include "mvskel/core/yaml/reader.hpp"
#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"

namespace mvskel::tracker::detector {
namespace {

using core::yaml::MapReader;
using core::yaml::Range;
using core::yaml::Value;

using tracker::for_each_joint;

std::vector<std::string> simulated_keys() {
  std::vector<std::string> keys = {"preset", "joint_sigma_factor", "min_joints_in_view", "emit_chest"};
  for (const auto& f : detail::kSimDoubleFields) keys.emplace_back(f.name);
  return keys;
}

void parse_simulated(const Value& section, SimulatedBackendParams& out) {
  using namespace detail;
  MapReader r = section.as_map(simulated_keys());
  // The preset first, whatever its position: the other keys override it.
  if (auto p = r.find("preset")) {
    const std::vector<std::string> names = simulated_backend_preset_names();
    out = *simulated_backend_preset(names[p->as_choice(names, "preset")]);
  }
  for (const auto& f : kSimDoubleFields) out.*(f.member) = r.number_or(f.name, out.*(f.member), Range::closed(f.lo, f.hi));
  out.min_joints_in_view = r.int_or("min_joints_in_view", out.min_joints_in_view, kMinJointsInViewLo, kMinJointsInViewHi);
  out.emit_chest = r.boolean_or("emit_chest", out.emit_chest);
  if (auto t = r.find("joint_sigma_factor"))
    for_each_joint(*t, [&](core::Joint j, const Value& v) {
      out.joint_sigma_factor[core::index(j)] = v.as_number(Range::closed(kJointSigmaFactorLo, kJointSigmaFactorHi));
    });
  // Checked once every key is read, so that the order of the keys does not matter. The error is
  // at the bound that the file sets (the lower one where it sets both).
  for (const auto& pair : kSimOrderedPairs) {
    const double lo = out.*(pair.lo), hi = out.*(pair.hi);
    if (lo <= hi) continue;
    const bool lo_set = r.has(pair.lo_name);
    if (!lo_set && !r.has(pair.hi_name)) continue;  // a preset's own pair: validate() below reports it
    const Value v = r.get(lo_set ? pair.lo_name : pair.hi_name);
    const Range allowed = lo_set ? Range::closed(-std::numeric_limits<double>::infinity(), hi) : Range::at_least(lo);
    v.fail("must be " + allowed.describe() + " (" + (lo_set ? pair.hi_name : pair.lo_name) + "), got " + v.as_string());
  }
  try {
    validate(out);  // what the table-driven checks above do not cover
  } catch (const core::InputError& e) {
    section.fail(e.message());
  }
}

// The lifter's limits are in validate(LifterSettings): it runs after each value is set, so that
// its message points at that value (the other fields are defaults or already checked).
void parse_lifting(const Value& section, LifterSettings& out) {
  MapReader r = section.as_map({"epsilon_px_at_1080p", "window", "min_confidence", "min_depth_m",
                                "max_depth_deviation_m", "min_valid_joints", "chest_rule", "inward_offsets",
                                "inward_offset_m"});
  const auto checked = [&](const Value& v) {
    try {
      validate(out);
    } catch (const core::InputError& e) {
      v.fail(e.message());
    }
  };
  const auto number = [&](const char* key, double& field) {
    if (auto v = r.find(key)) {
      field = v->as_number();
      checked(*v);
    }
  };
  number("epsilon_px_at_1080p", out.epsilon_px_at_1080p);
  if (auto v = r.find("window"))
    out.window = v->as_enum<DepthWindow>({{"disc", DepthWindow::Disc}, {"square", DepthWindow::Square}}, "window");
  number("min_confidence", out.min_confidence);
  number("min_depth_m", out.min_depth_m);
  number("max_depth_deviation_m", out.max_depth_deviation_m);
  if (auto v = r.find("min_valid_joints")) {
    out.min_valid_joints = static_cast<int>(v->as_integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    checked(*v);
  }
  if (auto v = r.find("chest_rule"))
    out.chest_rule = v->as_enum<ChestRule>(
        {{"off", ChestRule::Off}, {"original", ChestRule::Original}, {"along_spine", ChestRule::AlongSpine}}, "chest_rule");
  out.inward_offsets = r.boolean_or("inward_offsets", out.inward_offsets);
  if (auto t = r.find("inward_offset_m")) {
    out.inward_offset_m.fill(0.0);  // joints the table leaves out have no offset
    for_each_joint(*t, [&](core::Joint j, const Value& v) {
      out.inward_offset_m[core::index(j)] = v.as_number();
      checked(v);
    });
  }
}

}  // namespace

LifterSettings DetectorSettings::fitted_lifting(std::string_view backend) {
  static std::mutex mutex;
  static std::map<std::string, core::JointArray<double>, std::less<>> cache;
  const std::string_view name = calibration_for_backend(backend);
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) {
    const std::string file = "tracker/calibration/" + std::string(name) + ".yaml";
    core::JointArray<double> offsets{};
    try {
      const YAML::Node root = YAML::Load(std::string(fitted_calibration_text(name)));
      MapReader top = Value(root, file, "").as_map({"detector", "tracker"});
      (void)top.find("tracker");
      MapReader det = top.get("detector").as_map({"lifting"});
      MapReader lifting = det.get("lifting").as_map({"inward_offsets", "inward_offset_m"});
      (void)lifting.find("inward_offsets");
      for_each_joint(lifting.get("inward_offset_m"), [&](core::Joint j, const Value& v) {
        offsets[core::index(j)] = v.as_number(Range::closed(-1.0, 1.0));
      });
    } catch (const std::exception& e) {
      throw std::logic_error("the compiled-in " + file + " is malformed: " + e.what());
    }
    it = cache.emplace(std::string(name), offsets).first;
  }
  LifterSettings s;
  s.chest_rule = ChestRule::AlongSpine;  // the offsets put hips and neck at joint centres: no depth to replace
  s.inward_offsets = true;
  s.inward_offset_m = it->second;
  return s;
}

LifterSettings DetectorSettings::lifting_for(std::string_view b) const {
  LifterSettings s = lifting;
  if (!inward_offsets_given) s.inward_offset_m = fitted_lifting(calibration(b)).inward_offset_m;
  return s;
}

std::string_view DetectorSettings::calibration(std::string_view b) const {
  const std::string_view name = b.empty() ? std::string_view(backend) : b;
  if (name == "simulated") return calibration_for_backend(name, simulated.preset);
  return calibration_for_backend(name, cnn::cnn_tiling_name(cnn::parse_cnn_tiling(cnn, file)));
}

DetectorSettings parse_detector_settings(const YAML::Node& node, const std::string& file) {
  DetectorSettings out;
  out.file = file;
  MapReader r = Value(node, file, "detector").as_map_or_empty({"backend", "seed", "simulated", "cnn", "lifting"});
  if (auto b = r.find("backend")) {
    // cnn: the model is `cnn.model`; movenet / posenet / openpose name it here.
    const std::vector<std::string> backends = {"simulated", "cnn", "movenet", "posenet", "openpose"};
    out.backend = backends[b->as_choice(backends, "backend")];
  }
  if (auto s = r.find("seed")) out.seed = s->as_unsigned();
  if (auto s = r.find("simulated")) parse_simulated(*s, out.simulated);
  if (auto c = r.find("cnn")) {
    c->expect_map();
    out.cnn = c->node();  // the CNN backend's parser reads it (its marks point into the scene)
  }
  if (auto l = r.find("lifting")) {
    out.inward_offsets_given = l->is_map() && l->node()["inward_offset_m"].IsDefined();
    parse_lifting(*l, out.lifting);
  }
  return out;
}

}  // namespace mvskel::tracker::detector
