#include "scene/sensor_parser.hpp"

#include <vector>

#include "mvskel/sim/sensor/sensor_presets.hpp"
#include "scene/text_format.hpp"

namespace mvskel::sim::scene {
namespace {

using core::yaml::Range;

// One overridable field: its name in the file (the member's name), where it lives, what is valid.
template <class Params>
struct Field {
  const char* name;
  bool Params::*flag = nullptr;
  double Params::*number = nullptr;
  Range range = Range::any();
};

template <class Params>
Field<Params> flag(const char* name, bool Params::*m) {
  return {name, m, nullptr, Range::any()};
}
template <class Params>
Field<Params> number(const char* name, double Params::*m, Range r) {
  return {name, nullptr, m, r};
}

const std::vector<Field<sensor::DepthNoiseParams>>& depth_fields() {
  using D = sensor::DepthNoiseParams;
  static const std::vector<Field<D>> fields = {
      flag("axial", &D::axial),
      number("axial_a0_mm", &D::axial_a0_mm, Range::any()),
      number("axial_a1_mm", &D::axial_a1_mm, Range::any()),
      number("axial_a2_mm", &D::axial_a2_mm, Range::any()),
      number("axial_a3_mm", &D::axial_a3_mm, Range::any()),
      number("axial_scale", &D::axial_scale, Range::non_negative()),
      flag("lateral", &D::lateral),
      number("lateral_sigma_mm", &D::lateral_sigma_mm, Range::non_negative()),
      flag("quantise_mm", &D::quantise_mm),
      flag("range_clip", &D::range_clip),
      number("min_range_m", &D::min_range_m, Range::non_negative()),
      number("max_range_m", &D::max_range_m, Range::positive()),
      flag("grazing_dropout", &D::grazing_dropout),
      number("grazing_angle_deg", &D::grazing_angle_deg, Range{0.0, 90.0, false, true}),
      number("grazing_ramp_deg", &D::grazing_ramp_deg, Range::closed(0.0, 90.0)),
      flag("dark_dropout", &D::dark_dropout),
      number("dark_albedo_threshold", &D::dark_albedo_threshold, Range::probability()),
      flag("flying_pixels", &D::flying_pixels),
      number("flying_edge_jump_m", &D::flying_edge_jump_m, Range::positive()),
      number("flying_probability", &D::flying_probability, Range::probability()),
      flag("random_holes", &D::random_holes),
      number("hole_probability", &D::hole_probability, Range::probability()),
      flag("clustered_holes", &D::clustered_holes),
      // Poisson sampling by Knuth's method (core/random.hpp) is meant for means up to ~50.
      number("cluster_rate_per_frame", &D::cluster_rate_per_frame, Range::closed(0.0, 50.0)),
      number("cluster_radius_px", &D::cluster_radius_px, Range::closed(0.0, 100.0)),
      flag("distance_bias", &D::distance_bias),
      number("bias_per_m", &D::bias_per_m, Range::closed(-1.0, 1.0)),
      number("bias_ref_m", &D::bias_ref_m, Range::non_negative()),
  };
  return fields;
}

const std::vector<Field<sensor::ColourNoiseParams>>& colour_fields() {
  using C = sensor::ColourNoiseParams;
  static const std::vector<Field<C>> fields = {
      flag("enabled", &C::enabled),
      number("shot_noise_gain", &C::shot_noise_gain, Range::non_negative()),
      number("read_noise_sigma", &C::read_noise_sigma, Range::non_negative()),
  };
  return fields;
}

template <class Params>
void apply_overrides(const core::yaml::Value& value, const std::vector<Field<Params>>& fields, Params& params) {
  std::vector<std::string> names;
  for (const auto& f : fields) names.emplace_back(f.name);
  core::yaml::MapReader r = value.as_map(names);
  for (const auto& f : fields) {
    auto v = r.find(f.name);
    if (!v) continue;
    if (f.flag)
      params.*(f.flag) = v->as_bool();
    else
      params.*(f.number) = v->as_number(f.range);
  }
}

}  // namespace

sensor::SensorModelParams parse_sensor(const core::yaml::Value& value, const sensor::SensorModelParams& base) {
  const auto preset_of = [](const core::yaml::Value& v) {
    const std::string name = v.as_string();
    if (auto p = sensor::sensor_preset(name)) return *p;
    v.fail("unknown sensor preset '" + name + "' (valid: " + std::string(sensor::sensor_preset_names()) + ")");
  };
  if (value.is_scalar()) return preset_of(value);

  core::yaml::MapReader r = value.as_map({"preset", "depth", "colour"});
  sensor::SensorModelParams params = base;
  if (auto p = r.find("preset")) params = preset_of(*p);
  if (auto d = r.find("depth")) {
    apply_overrides(*d, depth_fields(), params.depth);
    if (params.depth.min_range_m >= params.depth.max_range_m)
      d->fail("min_range_m (" + num(params.depth.min_range_m) + ") must be below max_range_m (" +
              num(params.depth.max_range_m) + ")");
  }
  if (auto c = r.find("colour")) apply_overrides(*c, colour_fields(), params.colour);
  return params;
}

}  // namespace mvskel::sim::scene
