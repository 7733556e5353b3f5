// JSON-lines reading and writing (docs/formats.md). Readers check every field: a file written by
// another tool version or by hand fails loudly at its line rather than feeding zeros downstream.
#include "mvskel/core/io/jsonl.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <limits>
#include <initializer_list>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"

namespace mvskel::core::io {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

// A JSON value with the path that leads to it, for error messages.
class Field {
 public:
  Field(const json& v, std::string path, const SourceMark& where) : v_(v), path_(std::move(path)), where_(where) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, "field '" + path_ + "': " + what); }

  Field at(const char* key) const {
    const auto it = object().find(key);
    if (it == v_.end()) throw InputError(where_, "missing field '" + join(key) + "'");
    return Field(*it, join(key), where_);
  }
  bool has(const char* key) const { return object().contains(key); }
  Field at(std::size_t i) const { return Field(v_[i], path_ + "[" + std::to_string(i) + "]", where_); }

  const json& object() const {
    if (!v_.is_object()) fail("expected an object");
    return v_;
  }
  void only(std::initializer_list<std::string_view> known) const {
    for (auto it = object().begin(); it != v_.end(); ++it) {
      bool ok = false;
      for (auto k : known) ok = ok || k == it.key();
      if (!ok) throw InputError(where_, "unknown field '" + join(it.key()) + "'");
    }
  }
  std::size_t array_size() const {
    if (!v_.is_array()) fail("expected an array");
    return v_.size();
  }
  double number() const {
    if (!v_.is_number()) fail("expected a number");
    return v_.get<double>();
  }
  double number_in(double lo, double hi) const {
    const double x = number();
    if (!(x >= lo && x <= hi)) fail("value " + v_.dump() + " out of range [" + json(lo).dump() + ", " + json(hi).dump() + "]");
    return x;
  }
  std::int64_t integer() const {
    if (!v_.is_number_integer()) fail("expected an integer");
    return v_.get<std::int64_t>();
  }
  std::int64_t integer_in(std::int64_t lo, std::int64_t hi) const {
    const std::int64_t x = integer();
    if (x < lo || x > hi) fail("value " + v_.dump() + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  std::uint64_t unsigned_integer() const {
    if (!v_.is_number_unsigned()) fail("expected a non-negative integer");
    return v_.get<std::uint64_t>();
  }
  bool boolean() const {
    if (!v_.is_boolean()) fail("expected true or false");
    return v_.get<bool>();
  }
  std::string string() const {
    if (!v_.is_string()) fail("expected a string");
    return v_.get<std::string>();
  }
  // An array of N numbers, each with |x| <= max_abs.
  template <int N>
  Eigen::Matrix<double, N, 1> vec(double max_abs) const {
    if (array_size() != N) fail("expected an array of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = at(static_cast<std::size_t>(i)).number_in(-max_abs, max_abs);
    return out;
  }
  // A point within max_norm of the frame's origin.
  Eigen::Vector3d point(double max_norm) const {
    const Eigen::Vector3d p = vec<3>(max_norm);
    if (!(p.norm() <= max_norm)) fail("point " + v_.dump() + " is farther than " + json(max_norm).dump() + " m");
    return p;
  }
  // An array of at most `limit` elements.
  std::size_t array_size_at_most(std::size_t limit) const {
    const std::size_t n = array_size();
    if (n > limit) fail(std::to_string(n) + " entries, more than the limit of " + std::to_string(limit));
    return n;
  }
  double stamp() const { return number_in(0.0, JsonlLimits::kMaxStamp_s); }
  const std::string& path() const { return path_; }

 private:
  std::string join(std::string_view key) const { return path_.empty() ? std::string(key) : path_ + "." + std::string(key); }

  const json& v_;
  std::string path_;
  const SourceMark& where_;
};

// Repeated keys, which nlohmann::json would resolve silently (the last one wins), found while
// parsing: a stack of the open objects and arrays gives the repeated key's path.
class DuplicateKeyCheck {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        count_element();
        open_.push_back({event == E::object_start, {}, {}, 0});
        break;
      case E::object_end:
      case E::array_end: open_.pop_back(); break;
      case E::key: {
        Open& o = open_.back();
        const std::string& key = parsed.get_ref<const std::string&>();
        if (std::find(o.keys.begin(), o.keys.end(), key) != o.keys.end()) {
          duplicate_ = path() + (open_.size() > 1 ? "." : "") + key;
          return false;  // stops nothing (nlohmann keeps parsing), but drops the value
        }
        o.keys.push_back(key);
        o.key = key;
        break;
      }
      case E::value: count_element(); break;
    }
    return true;
  }
  const std::optional<std::string>& duplicate() const { return duplicate_; }

 private:
  struct Open {
    bool object;
    std::vector<std::string> keys;  // a line's objects have at most 15 keys: a scan beats a set
    std::string key;
    std::size_t elements;
  };
  void count_element() {
    if (!open_.empty() && !open_.back().object) ++open_.back().elements;
  }
  std::string path() const {
    std::string p;
    for (std::size_t i = 1; i < open_.size(); ++i) {
      const Open& parent = open_[i - 1];
      if (parent.object) p += (p.empty() ? "" : ".") + parent.key;
      else p += "[" + std::to_string(parent.elements - 1) + "]";
    }
    return p;
  }
  std::vector<Open> open_;
  std::optional<std::string> duplicate_;
};

// nlohmann's messages start with "[json.exception.parse_error.101] "; the reader's own prefix
// ("not valid JSON") says the same.
std::string json_message(const json::exception& e) {
  const std::string what = e.what();
  const std::size_t end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2) : what;
}

}  // namespace

json parse_json_line(const std::string& line, const SourceMark& where) {
  DuplicateKeyCheck check;
  json doc;
  try {
    doc = json::parse(line, std::ref(check));
  } catch (const json::exception& e) {
    // Syntax errors, and numbers past a double's range (1e999: out_of_range.406).
    throw InputError(where, "not valid JSON: " + json_message(e));
  }
  if (check.duplicate()) throw InputError(where, "field '" + *check.duplicate() + "' appears twice");
  return doc;
}

namespace {

template <class V>
ojson array_of(const V& v) {
  ojson a = ojson::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Joint joint_key(const Field& parent, const std::string& key, const SourceMark& where) {
  if (auto j = joint_from_name(key)) return *j;
  try {
    return parse_joint(key, where);
  } catch (const InputError& e) {
    throw InputError(where, "field '" + parent.path() + "': " + e.message());
  }
}

// A float confidence as the shortest decimal that reads back to the same float (0.8f -> 0.8, not
// 0.800000011920929).
double short_float(float x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
}

}  // namespace

std::string format_detection_line(const Detection& d) {
  ojson o;
  o["camera_index"] = d.camera_index;
  o["camera_name"] = d.camera_name;
  o["frame_index"] = d.frame_index;
  o["stamp_s"] = d.stamp_s;
  ojson skeletons = ojson::array();
  for (const DetectedSkeleton& s : d.skeletons) {
    ojson joints = ojson::object();
    for (int i = 0; i < kNumJoints; ++i) {
      const DetectedJoint& j = s.joints[i];
      ojson jo;
      jo["p_camera_m"] = array_of(j.p_camera_m);
      jo["uv_px"] = array_of(j.uv_px);
      jo["confidence"] = short_float(j.confidence);
      jo["valid"] = j.valid;
      joints[std::string(joint_name(static_cast<Joint>(i)))] = std::move(jo);
    }
    ojson so;
    so["confidence"] = short_float(s.confidence);
    so["joints"] = std::move(joints);
    skeletons.push_back(std::move(so));
  }
  o["skeletons"] = std::move(skeletons);
  return o.dump();
}

Detection parse_detection_line(const std::string& line, const SourceMark& where) {
  using L = JsonlLimits;
  const json doc = parse_json_line(line, where);
  const Field root(doc, "", where);
  root.only({"camera_index", "camera_name", "frame_index", "stamp_s", "skeletons"});
  Detection d;
  const std::int64_t ci = root.at("camera_index").integer();
  if (ci < 0 || ci > 1'000'000) root.at("camera_index").fail("must be in [0, 1000000]");
  d.camera_index = static_cast<int>(ci);
  d.camera_name = root.at("camera_name").string();
  d.frame_index = root.at("frame_index").unsigned_integer();
  d.stamp_s = root.at("stamp_s").stamp();
  const Field skeletons = root.at("skeletons");
  const std::size_t n = skeletons.array_size_at_most(L::kMaxSkeletonsPerDetection);
  d.skeletons.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Field s = skeletons.at(k);
    s.only({"confidence", "joints"});
    DetectedSkeleton& out = d.skeletons[k];
    out.confidence = static_cast<float>(s.at("confidence").number_in(0.0, 1.0));
    const Field joints = s.at("joints");
    for (auto it = joints.object().begin(); it != joints.object().end(); ++it) {
      const Joint joint = joint_key(joints, it.key(), where);
      const Field j(it.value(), joints.path() + "." + it.key(), where);
      j.only({"p_camera_m", "uv_px", "confidence", "valid"});
      DetectedJoint& dj = out.joints[index(joint)];
      dj.p_camera_m = j.at("p_camera_m").point(L::kMaxCameraDistance_m);
      dj.uv_px = j.at("uv_px").vec<2>(L::kMaxPixel_px);
      dj.confidence = static_cast<float>(j.at("confidence").number_in(0.0, 1.0));
      dj.valid = j.at("valid").boolean();
      // In front of the camera (OpenCV frame: z forward); an invalid joint's point is not used.
      if (dj.valid && !(dj.p_camera_m.z() > 0.0)) j.at("p_camera_m").fail("a valid joint needs z > 0");
    }
  }
  return d;
}

std::string format_track_line(const TrackFrame& f) {
  ojson o;
  o["stamp_s"] = f.stamp_s;
  o["camera_index"] = f.camera_index;
  o["frame_index"] = f.frame_index;
  ojson tracks = ojson::array();
  for (const TrackEstimate& t : f.tracks) {
    ojson to;
    to["id"] = t.id;
    to["created_s"] = t.created_s;
    to["last_seen_s"] = t.last_seen_s;
    to["age_s"] = t.age_s();
    to["detections"] = t.detections;
    to["validated"] = t.validated;
    to["centroid_xy_m"] = array_of(t.centroid_xy_m);
    to["centroid_v_xy_mps"] = array_of(t.centroid_v_xy_mps);
    ojson joints = ojson::object();
    for (int i = 0; i < kNumJoints; ++i) {
      const JointEstimate& j = t.joints[i];
      if (!j.present) continue;
      ojson jo;
      jo["p_world_m"] = array_of(j.p_world_m);
      jo["v_world_mps"] = array_of(j.v_world_mps);
      const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> c = j.cov_p_m2;
      jo["cov_p_m2"] = array_of(Eigen::Map<const Eigen::Matrix<double, 9, 1>>(c.data()));
      jo["confidence"] = j.confidence;
      jo["last_seen_s"] = j.last_seen_s;
      joints[std::string(joint_name(static_cast<Joint>(i)))] = std::move(jo);
    }
    to["joints"] = std::move(joints);
    ojson baselines = ojson::object();
    for (const BaselineEstimate& b : t.baselines) {
      ojson bo = ojson::object();
      for (int i = 0; i < kNumJoints; ++i) {
        const BaselineJoint& j = b.joints[i];
        if (!j.present) continue;
        bo[std::string(joint_name(static_cast<Joint>(i)))] = ojson{{"p_world_m", array_of(j.p_world_m)}, {"samples", j.samples}};
      }
      baselines["maf" + std::to_string(b.window)] = std::move(bo);
    }
    to["baselines"] = std::move(baselines);
    tracks.push_back(std::move(to));
  }
  o["tracks"] = std::move(tracks);
  return o.dump();
}

TrackFrame parse_track_line(const std::string& line, const SourceMark& where) {
  using L = JsonlLimits;
  const json doc = parse_json_line(line, where);
  const Field root(doc, "", where);
  root.only({"stamp_s", "camera_index", "frame_index", "tracks"});
  TrackFrame f;
  f.stamp_s = root.at("stamp_s").stamp();
  const std::int64_t ci = root.at("camera_index").integer();
  if (ci < -1 || ci > 1'000'000) root.at("camera_index").fail("must be in [-1, 1000000]");
  f.camera_index = static_cast<int>(ci);
  f.frame_index = root.at("frame_index").unsigned_integer();
  const Field tracks = root.at("tracks");
  f.tracks.resize(tracks.array_size_at_most(L::kMaxTracksPerLine));
  for (std::size_t k = 0; k < f.tracks.size(); ++k) {
    const Field t = tracks.at(k);
    t.only({"id", "created_s", "last_seen_s", "age_s", "detections", "validated", "centroid_xy_m",
            "centroid_v_xy_mps", "joints", "baselines"});
    TrackEstimate& e = f.tracks[k];
    e.stamp_s = f.stamp_s;
    e.id = t.at("id").unsigned_integer();
    e.created_s = t.at("created_s").stamp();
    e.last_seen_s = t.at("last_seen_s").stamp();
    t.at("age_s").number();  // derived (stamp_s - created_s); checked, not stored
    e.detections = static_cast<int>(t.at("detections").integer_in(0, std::numeric_limits<int>::max()));
    e.validated = t.at("validated").boolean();
    e.centroid_xy_m = t.at("centroid_xy_m").vec<2>(L::kMaxWorldDistance_m);
    e.centroid_v_xy_mps = t.at("centroid_v_xy_mps").vec<2>(L::kMaxSpeed_mps);
    const Field joints = t.at("joints");
    for (auto it = joints.object().begin(); it != joints.object().end(); ++it) {
      const Joint joint = joint_key(joints, it.key(), where);
      const Field j(it.value(), joints.path() + "." + it.key(), where);
      j.only({"p_world_m", "v_world_mps", "cov_p_m2", "confidence", "last_seen_s"});
      JointEstimate& je = e.joints[index(joint)];
      je.present = true;
      je.p_world_m = j.at("p_world_m").point(L::kMaxWorldDistance_m);
      je.v_world_mps = j.at("v_world_mps").vec<3>(L::kMaxSpeed_mps);
      const Eigen::Matrix<double, 9, 1> c = j.at("cov_p_m2").vec<9>(L::kMaxVariance_m2);
      je.cov_p_m2 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.data());
      je.confidence = j.at("confidence").number_in(0.0, 1.0);
      je.last_seen_s = j.at("last_seen_s").stamp();
    }
    const Field baselines = t.at("baselines");
    for (auto it = baselines.object().begin(); it != baselines.object().end(); ++it) {
      const Field b(it.value(), baselines.path() + "." + it.key(), where);
      const std::string& name = it.key();
      int window = 0;
      if (name.size() < 4 || name.size() > 9 || name.compare(0, 3, "maf") != 0 ||
          std::sscanf(name.c_str() + 3, "%d", &window) != 1 || window < 1 || "maf" + std::to_string(window) != name)
        b.fail("baseline names are maf<k>");
      BaselineEstimate be;
      be.window = window;
      for (auto jt = b.object().begin(); jt != b.object().end(); ++jt) {
        const Joint joint = joint_key(b, jt.key(), where);
        const Field j(jt.value(), b.path() + "." + jt.key(), where);
        j.only({"p_world_m", "samples"});
        BaselineJoint& bj = be.joints[index(joint)];
        bj.present = true;
        bj.p_world_m = j.at("p_world_m").point(L::kMaxWorldDistance_m);
        bj.samples = static_cast<int>(j.at("samples").integer_in(0, window));
      }
      e.baselines.push_back(be);
    }
  }
  return f;
}

namespace {

template <class F>
void for_each_line(const std::filesystem::path& file, std::size_t max_line_bytes, F&& f) {
  LineReader in(file, max_line_bytes);
  std::string line;
  while (in.next(line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    f(line, SourceMark{file.string(), in.line_number(), 0});
  }
}

}  // namespace

void for_each_detection(const std::filesystem::path& file,
                        const std::function<void(Detection&&, const SourceMark&)>& sink) {
  for_each_line(file, JsonlLimits::kMaxDetectionLineBytes,
                [&](const std::string& line, const SourceMark& where) { sink(parse_detection_line(line, where), where); });
}

std::vector<Detection> read_detections(const std::filesystem::path& file) {
  std::vector<Detection> out;
  for_each_detection(file, [&](Detection&& d, const SourceMark&) { out.push_back(std::move(d)); });
  return out;
}

std::vector<TrackFrame> read_tracks(const std::filesystem::path& file) {
  std::vector<TrackFrame> out;
  for_each_line(file, JsonlLimits::kMaxTrackLineBytes,
                [&](const std::string& line, const SourceMark& where) { out.push_back(parse_track_line(line, where)); });
  return out;
}

void write_detections(const std::filesystem::path& file, const std::vector<Detection>& detections) {
  AtomicLineWriter w(file);
  for (const Detection& d : detections) w.write_line(format_detection_line(d));
  w.commit();
}

void write_tracks(const std::filesystem::path& file, const std::vector<TrackFrame>& frames) {
  AtomicLineWriter w(file);
  for (const TrackFrame& f : frames) w.write_line(format_track_line(f));
  w.commit();
}

}  // namespace mvskel::core::io
