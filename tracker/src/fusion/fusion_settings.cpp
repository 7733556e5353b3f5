// Strict reading of the `tracker:` section. A small reader of its own (the project's generic
// strict YAML reader was written in parallel; the two can be unified).
#include "mvskel/tracker/fusion_settings.hpp"

#include <functional>
#include <limits>
#include <initializer_list>
#include <string_view>

#include "mvskel/core/error.hpp"

namespace mvskel {
namespace {

SourceMark mark_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

class Section {
 public:
  Section(const YAML::Node& node, const std::string& file, std::string path)
      : node_(node), file_(file), path_(std::move(path)) {
    if (!node_.IsMap()) throw InputError(mark_of(node_, file_), "'" + path_ + "' must be a mapping");
  }

  // Rejects keys outside `known`, naming the first unknown one at its own position.
  void only(std::initializer_list<std::string_view> known) const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (auto k : known) ok = ok || k == key;
      if (!ok) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        throw InputError(mark_of(kv.first, file_), "unknown key '" + key + "' in '" + path_ + "' (known: " + list + ")");
      }
    }
  }

  Section child(const char* key) const { return Section(get(key), file_, path_ + "." + key); }
  bool has(const char* key) const { return static_cast<bool>(get(key)); }

  void number(const char* key, double& out, double lo, double hi, bool lo_open = false) const {
    const YAML::Node n = get(key);
    if (!n) return;
    double v = 0;
    try {
      if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(mark_of(n, file_), "'" + path_ + "." + key + "' must be a number");
    }
    if (!(lo_open ? v > lo : v >= lo) || !(v <= hi))
      throw InputError(mark_of(n, file_), "'" + path_ + "." + key + "' = " + n.Scalar() + " is out of range " +
                                              (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]");
    out = v;
  }

  void integer(const char* key, int& out, int lo, int hi) const {
    const YAML::Node n = get(key);
    if (!n) return;
    int v = 0;
    try {
      if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
      v = n.as<int>();
    } catch (const YAML::Exception&) {
      throw InputError(mark_of(n, file_), "'" + path_ + "." + key + "' must be an integer");
    }
    if (v < lo || v > hi)
      throw InputError(mark_of(n, file_), "'" + path_ + "." + key + "' = " + n.Scalar() + " is out of range [" +
                                              std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = v;
  }

  void boolean(const char* key, bool& out) const {
    const YAML::Node n = get(key);
    if (!n) return;
    try {
      if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
      out = n.as<bool>();
    } catch (const YAML::Exception&) {
      throw InputError(mark_of(n, file_), "'" + path_ + "." + key + "' must be true or false");
    }
  }

  void integer_list(const char* key, std::vector<int>& out, int lo, int hi) const {
    const YAML::Node n = get(key);
    if (!n) return;
    if (!n.IsSequence()) throw InputError(mark_of(n, file_), "'" + path_ + "." + key + "' must be a list of integers");
    std::vector<int> values;
    for (const auto& e : n) {
      int v = 0;
      try {
        if (!e.IsScalar()) throw YAML::BadConversion(e.Mark());
        v = e.as<int>();
      } catch (const YAML::Exception&) {
        throw InputError(mark_of(e, file_), "'" + path_ + "." + key + "' must be a list of integers");
      }
      if (v < lo || v > hi)
        throw InputError(mark_of(e, file_), "'" + path_ + "." + key + "' entry " + e.Scalar() + " is out of range [" +
                                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
      for (int w : values)
        if (w == v) throw InputError(mark_of(e, file_), "'" + path_ + "." + key + "' lists " + e.Scalar() + " twice");
      values.push_back(v);
    }
    out = std::move(values);
  }

 private:
  // Read through a const node: operator[] on a non-const one may add the key.
  YAML::Node get(const char* key) const { return static_cast<const YAML::Node&>(node_)[key]; }

  static std::string fmt(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

  YAML::Node node_;
  const std::string& file_;
  std::string path_;
};

constexpr double kBig = 1e9;

}  // namespace

FusionSettings parse_fusion_settings(const YAML::Node& node, const std::string& file) {
  FusionSettings s;
  if (!node || node.IsNull()) return s;
  const Section top(node, file, "tracker");
  top.only({"late_window_s", "association", "joint_filter", "life_cycle", "confidence", "maf_windows"});
  top.number("late_window_s", s.late_window_s, 0.0, 10.0);
  top.integer_list("maf_windows", s.maf_windows, 1, 1000);

  if (top.has("association")) {
    const Section a = top.child("association");
    a.only({"gate_probability", "max_distance_m", "log_det_term", "confidence_weight", "centroid_sigma_m",
            "centroid_accel_psd_m2ps3", "centroid_velocity_variance_m2ps2"});
    auto& o = s.association;
    a.number("gate_probability", o.gate_probability, 0.5, 1.0 - 1e-12);
    a.number("max_distance_m", o.max_distance_m, 0.0, 1000.0, true);
    a.boolean("log_det_term", o.log_det_term);
    a.number("confidence_weight", o.confidence_weight, 0.0, kBig);
    a.number("centroid_sigma_m", o.centroid_sigma_m, 0.0, 10.0, true);
    a.number("centroid_accel_psd_m2ps3", o.centroid_accel_psd_m2ps3, 0.0, kBig, true);
    a.number("centroid_velocity_variance_m2ps2", o.centroid_velocity_variance_m2ps2, 0.0, kBig, true);
  }
  if (top.has("joint_filter")) {
    const Section j = top.child("joint_filter");
    j.only({"accel_psd_m2ps3", "noise", "initial_velocity_variance_m2ps2", "reset_after_s", "max_output_sigma_m",
            "outlier_gate_probability", "outlier_reset_after", "left_right_gate_probability",
            "left_right_track_flip_after", "ukf"});
    auto& o = s.joint_filter;
    j.number("accel_psd_m2ps3", o.accel_psd_m2ps3, 0.0, kBig, true);
    j.number("initial_velocity_variance_m2ps2", o.initial_velocity_variance_m2ps2, 0.0, kBig, true);
    j.number("reset_after_s", o.reset_after_s, 0.0, 3600.0, true);
    j.number("outlier_gate_probability", o.outlier_gate_probability, 0.0, 1.0 - 1e-12);
    j.integer("outlier_reset_after", o.outlier_reset_after, 1, 1000000);
    j.number("max_output_sigma_m", o.max_output_sigma_m, 0.0, std::numeric_limits<double>::infinity(), true);
    j.number("left_right_gate_probability", o.left_right_gate_probability, 0.0, 1.0 - 1e-12);
    j.integer("left_right_track_flip_after", o.left_right_track_flip_after, 1, 1000000);
    if (j.has("noise")) {
      const Section n = j.child("noise");
      n.only({"sigma_lateral_m", "sigma_depth_m", "lateral_per_m", "depth_per_m2"});
      n.number("sigma_lateral_m", o.noise.sigma_lateral_m, 0.0, 10.0, true);
      n.number("sigma_depth_m", o.noise.sigma_depth_m, 0.0, 10.0, true);
      n.number("lateral_per_m", o.noise.lateral_per_m, 0.0, 10.0);
      n.number("depth_per_m2", o.noise.depth_per_m2, 0.0, 10.0);
    }
    if (j.has("ukf")) {
      const Section u = j.child("ukf");
      u.only({"alpha", "beta", "kappa"});
      u.number("alpha", o.ukf.alpha, 0.0, 10.0, true);
      u.number("beta", o.ukf.beta, 0.0, 10.0);
      u.number("kappa", o.ukf.kappa, -5.9, 100.0);  // with alpha > 0: alpha^2 (6 + kappa) > 0
    }
  }
  if (top.has("life_cycle")) {
    const Section l = top.child("life_cycle");
    l.only({"min_confidence", "min_valid_joints", "validate_after", "timeout_validated_s",
            "timeout_unvalidated_s", "duplicate_radius_m", "max_tracks"});
    auto& o = s.life_cycle;
    l.number("min_confidence", o.min_confidence, 0.0, 1.0);
    l.integer("min_valid_joints", o.min_valid_joints, 1, 15);
    l.integer("validate_after", o.validate_after, 1, 1000000);
    l.number("timeout_validated_s", o.timeout_validated_s, 0.0, 3600.0, true);
    l.number("timeout_unvalidated_s", o.timeout_unvalidated_s, 0.0, 3600.0, true);
    l.number("duplicate_radius_m", o.duplicate_radius_m, 0.0, 10.0);
    l.integer("max_tracks", o.max_tracks, 1, 10000);
  }
  if (top.has("confidence")) {
    const Section c = top.child("confidence");
    c.only({"recency_tau_s", "sigma_ref_m"});
    c.number("recency_tau_s", s.confidence.recency_tau_s, 0.0, 3600.0, true);
    c.number("sigma_ref_m", s.confidence.sigma_ref_m, 0.0, 10.0, true);
  }
  return s;
}

}  // namespace mvskel
