// Strict reading of the `tracker:` section with core's YAML reader (messages name file:line:col,
// the dotted key and the bad value). The ranges are the fusion node's: docs/fusion.md says why.
#include "mvskel/tracker/fusion/fusion_settings.hpp"

#include <array>
#include <map>
#include <mutex>
#include <stdexcept>
#include <span>
#include <string_view>

#include "mvskel/core/joints.hpp"
#include "fitted_calibration.hpp"
#include "joint_table.hpp"
#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::tracker::fusion {
namespace {

using core::yaml::MapReader;
using core::yaml::Range;

// Upper bound of the densities and variances that have no natural one: finite, far past use.
constexpr double kBig = 1e9;

void parse_association(const core::yaml::Value& v, AssociationSettings& o) {
  MapReader a = v.as_map({"gate_probability", "max_distance_m", "log_det_term", "confidence_weight",
                          "centroid_sigma_m", "centroid_accel_psd_m2ps3", "centroid_velocity_variance_m2ps2"});
  // p < 1: the gate is chi_square_quantile(p, 2), infinite at 1.
  o.gate_probability = a.number_or("gate_probability", o.gate_probability, Range::half_open(0.5, 1.0));
  o.max_distance_m = a.number_or("max_distance_m", o.max_distance_m, Range::left_open(0.0, 1000.0));
  o.log_det_term = a.boolean_or("log_det_term", o.log_det_term);
  o.confidence_weight = a.number_or("confidence_weight", o.confidence_weight, Range::closed(0.0, kBig));
  o.centroid_sigma_m = a.number_or("centroid_sigma_m", o.centroid_sigma_m, Range::left_open(0.0, 10.0));
  o.centroid_accel_psd_m2ps3 =
      a.number_or("centroid_accel_psd_m2ps3", o.centroid_accel_psd_m2ps3, Range::left_open(0.0, kBig));
  o.centroid_velocity_variance_m2ps2 =
      a.number_or("centroid_velocity_variance_m2ps2", o.centroid_velocity_variance_m2ps2, Range::left_open(0.0, kBig));
}

// The four coefficients of a JointNoise, with their ranges.
struct JointNoiseField {
  std::string_view key;
  double JointNoise::*member;
  Range range;
};
const std::array<JointNoiseField, 4> kJointNoiseFields{{
    {"sigma_lateral_m", &JointNoise::sigma_lateral_m, Range::left_open(0.0, 10.0)},
    {"lateral_per_m", &JointNoise::lateral_per_m, Range::closed(0.0, 10.0)},
    {"sigma_depth_m", &JointNoise::sigma_depth_m, Range::left_open(0.0, 10.0)},
    {"depth_per_m2", &JointNoise::depth_per_m2, Range::closed(0.0, 10.0)},
}};

// Reads the coefficients present in `r` into every joint of `joints`.
template <class Joints>
void read_joint_noise(MapReader& r, Joints&& joints) {
  for (const JointNoiseField& f : kJointNoiseFields)
    if (auto x = r.find(f.key)) {
      const double value = x->as_number(f.range);
      for (JointNoise& j : joints) j.*(f.member) = value;
    }
}

// {r_wrist: {sigma_lateral_m: ..., ...}, ...}: the coefficients given for each joint named.
void parse_joints_noise(const core::yaml::Value& table, core::JointArray<JointNoise>& joints) {
  std::vector<std::string> keys;
  for (const JointNoiseField& f : kJointNoiseFields) keys.emplace_back(f.key);
  for_each_joint(table, [&](core::Joint joint, const core::yaml::Value& jv) {
    MapReader one = jv.as_map(keys);
    read_joint_noise(one, std::span<JointNoise>(&joints[core::index(joint)], 1));
  });
}

// `noise:` sets a coefficient for every joint; `noise: joints: {r_wrist: {...}}` then one joint's.
void parse_noise(const core::yaml::Value& v, MeasurementNoise& o) {
  std::vector<std::string> keys;
  for (const JointNoiseField& f : kJointNoiseFields) keys.emplace_back(f.key);
  for (const char* k : {"joints", "depth_gate_probability", "bearing_min_confidence", "initial_depth_sigma_m"})
    keys.emplace_back(k);
  MapReader n = v.as_map(keys);
  read_joint_noise(n, o.joint);
  if (auto t = n.find("joints")) parse_joints_noise(*t, o.joint);
  // 0 switches the depth check off (every lifted depth is applied after its bearing).
  o.depth_gate_probability = n.number_or("depth_gate_probability", o.depth_gate_probability, Range::half_open(0.0, 1.0));
  o.bearing_min_confidence = n.number_or("bearing_min_confidence", o.bearing_min_confidence, Range::probability());
  o.initial_depth_sigma_m = n.number_or("initial_depth_sigma_m", o.initial_depth_sigma_m, Range::closed(0.0, 10.0));
}

void parse_joint_filter(const core::yaml::Value& v, JointFilterSettings& o) {
  MapReader j = v.as_map({"accel_psd_m2ps3", "measurement", "noise", "initial_velocity_variance_m2ps2", "reset_after_s",
                          "max_output_sigma_m", "outlier_gate_probability", "outlier_reset_after",
                          "left_right_gate_probability", "left_right_track_flip_after", "bone_length_sigma_m",
                          "bone_length_min_samples", "ukf"});
  o.accel_psd_m2ps3 = j.number_or("accel_psd_m2ps3", o.accel_psd_m2ps3, Range::left_open(0.0, kBig));
  o.initial_velocity_variance_m2ps2 =
      j.number_or("initial_velocity_variance_m2ps2", o.initial_velocity_variance_m2ps2, Range::left_open(0.0, kBig));
  o.reset_after_s = j.number_or("reset_after_s", o.reset_after_s, Range::left_open(0.0, 3600.0));
  // 0 switches the gate off; below 1 as the association gate's p.
  o.outlier_gate_probability =
      j.number_or("outlier_gate_probability", o.outlier_gate_probability, Range::half_open(0.0, 1.0));
  o.outlier_reset_after = j.int_or("outlier_reset_after", o.outlier_reset_after, 1, 1000000);
  // A value past any filter's spread (kBig) leaves reset_after_s alone to decide.
  o.max_output_sigma_m = j.number_or("max_output_sigma_m", o.max_output_sigma_m, Range::left_open(0.0, kBig));
  o.left_right_gate_probability =
      j.number_or("left_right_gate_probability", o.left_right_gate_probability, Range::half_open(0.0, 1.0));
  o.left_right_track_flip_after = j.int_or("left_right_track_flip_after", o.left_right_track_flip_after, 1, 1000000);
  o.bone_length_sigma_m = j.number_or("bone_length_sigma_m", o.bone_length_sigma_m, Range::closed(0.0, 1.0));
  o.bone_length_min_samples = j.int_or("bone_length_min_samples", o.bone_length_min_samples, 1, 1000000);
  if (auto m = j.find("measurement"))
    o.noise.kind = m->as_enum<MeasurementKind>(
        {{"bearing", MeasurementKind::Bearing}, {"position", MeasurementKind::Position}}, "measurement");
  if (auto nv = j.find("noise")) parse_noise(*nv, o.noise);
  if (auto uv = j.find("ukf")) {
    MapReader u = uv->as_map({"alpha", "beta", "kappa"});
    o.ukf.alpha = u.number_or("alpha", o.ukf.alpha, Range::left_open(0.0, 10.0));
    o.ukf.beta = u.number_or("beta", o.ukf.beta, Range::closed(0.0, 10.0));
    o.ukf.kappa = u.number_or("kappa", o.ukf.kappa, Range::closed(-5.9, 100.0));  // alpha^2 (6 + kappa) > 0
  }
}

void parse_life_cycle(const core::yaml::Value& v, LifeCycleSettings& o) {
  MapReader l = v.as_map({"min_confidence", "min_valid_joints", "validate_after", "timeout_validated_s",
                          "timeout_unvalidated_s", "duplicate_radius_m", "max_tracks"});
  o.min_confidence = l.number_or("min_confidence", o.min_confidence, Range::probability());
  o.min_valid_joints = l.int_or("min_valid_joints", o.min_valid_joints, 1, core::kNumJoints);
  o.validate_after = l.int_or("validate_after", o.validate_after, 1, 1000000);
  o.timeout_validated_s = l.number_or("timeout_validated_s", o.timeout_validated_s, Range::left_open(0.0, 3600.0));
  o.timeout_unvalidated_s =
      l.number_or("timeout_unvalidated_s", o.timeout_unvalidated_s, Range::left_open(0.0, 3600.0));
  o.duplicate_radius_m = l.number_or("duplicate_radius_m", o.duplicate_radius_m, Range::closed(0.0, 10.0));
  o.max_tracks = l.int_or("max_tracks", o.max_tracks, 1, 10000);
}

}  // namespace

core::JointArray<JointNoise> MeasurementNoise::fitted_joint_noise(std::string_view backend) {
  // Parsed once per calibrated backend from the compiled-in calibrate-noise output.
  static std::mutex mutex;
  static std::map<std::string, core::JointArray<JointNoise>, std::less<>> cache;
  const std::string_view name = calibration_for_backend(backend);
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  core::JointArray<JointNoise> joints = isotropic_paper_noise();
  const std::string file = "tracker/calibration/" + std::string(name) + ".yaml";
  try {
    const YAML::Node root = YAML::Load(std::string(fitted_calibration_text(name)));
    MapReader top = core::yaml::Value(root, file, "").as_map({"detector", "tracker"});
    (void)top.find("detector");
    MapReader tr = top.get("tracker").as_map({"joint_filter"});
    MapReader jf = tr.get("joint_filter").as_map({"noise"});
    MapReader noise = jf.get("noise").as_map({"joints"});
    parse_joints_noise(noise.get("joints"), joints);
  } catch (const std::exception& e) {
    throw std::logic_error("the compiled-in " + file + " is malformed: " + e.what());
  }
  return cache.emplace(std::string(name), joints).first->second;
}

core::JointArray<JointNoise> MeasurementNoise::isotropic_paper_noise() {
  core::JointArray<JointNoise> n;
  n.fill(JointNoise{});
  return n;
}

FusionSettings paper_fusion_settings() {
  FusionSettings s;
  s.joint_filter.noise.kind = MeasurementKind::Position;
  s.joint_filter.noise.joint = MeasurementNoise::isotropic_paper_noise();
  s.joint_filter.accel_psd_m2ps3 = kPaperAccelPsd_m2ps3;
  s.joint_filter.outlier_gate_probability = 0.0;
  s.joint_filter.bone_length_sigma_m = 0.0;
  s.joint_filter.max_output_sigma_m = 1e9;
  return s;
}

FusionSettings parse_fusion_settings(const YAML::Node& node, const std::string& file, std::string_view backend) {
  FusionSettings s;
  s.joint_filter.noise.joint = MeasurementNoise::fitted_joint_noise(backend);
  MapReader top = core::yaml::Value(node, file, "tracker")
                      .as_map_or_empty({"preset", "late_window_s", "association", "joint_filter", "life_cycle", "confidence",
                                        "maf_windows"});
  // The preset first, whatever its position: the other keys override it.
  if (auto p = top.find("preset")) {
    p->as_choice({"paper"}, "preset");
    s = paper_fusion_settings();
  }
  s.late_window_s = top.number_or("late_window_s", s.late_window_s, Range::closed(0.0, 10.0));
  if (auto w = top.find("maf_windows")) {
    s.maf_windows.clear();
    for (const std::int64_t k : w->as_distinct_integers(1, 1000)) s.maf_windows.push_back(static_cast<int>(k));
  }
  if (auto a = top.find("association")) parse_association(*a, s.association);
  if (auto j = top.find("joint_filter")) parse_joint_filter(*j, s.joint_filter);
  if (auto l = top.find("life_cycle")) parse_life_cycle(*l, s.life_cycle);
  if (auto c = top.find("confidence")) {
    MapReader r = c->as_map({"recency_tau_s", "sigma_ref_m"});
    s.confidence.recency_tau_s = r.number_or("recency_tau_s", s.confidence.recency_tau_s, Range::left_open(0.0, 3600.0));
    s.confidence.sigma_ref_m = r.number_or("sigma_ref_m", s.confidence.sigma_ref_m, Range::left_open(0.0, 10.0));
  }
  return s;
}

}  // namespace mvskel::tracker::fusion
