#pragma once
// Strict reading of YAML input files (scene files and their detector/tracker sections).
//
// Every value read through this header either comes back checked (type, range, size, name) or
// throws an InputError whose mark is the value's own line and column (1-based), so the CLI can
// print `scene.yaml:12:5: cameras[0].clock.rate_hz: must be > 0, got 0`. Nothing is defaulted
// silently: a key that is not in a mapping's list of valid keys is an error naming the valid ones.
//
// Usage, e.g. for the tracker's section of a scene:
//
//   yaml::Value section(scene.tracker, scene.path.string(), "tracker");
//   yaml::MapReader r = section.as_map({"gate_m", "max_age_s", "filter"});  // unknown keys: error
//   settings.gate_m = r.number_or("gate_m", 0.5, yaml::Range::positive());
//   if (auto f = r.find("filter"))
//     settings.filter = f->as_enum<FilterKind>({{"ukf", FilterKind::Ukf}, {"maf", FilterKind::Maf}});
//   r.finish();  // optional: a valid key that this path did not use is an error ("has no effect")
//
// A null section (absent from the file) reads as an empty mapping through as_map_or_empty().
//
// A Value carries its node, the file label and its dotted path (`cameras[2].pose.look_at`), which
// prefixes every message.
#include <array>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "mvskel/core/error.hpp"

namespace mvskel::core::yaml {

// An interval of allowed numbers; each end open or closed.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = true;
  bool hi_inclusive = true;

  static Range any() { return {}; }
  static Range positive() { return {0.0, Range{}.hi, false, true}; }       // (0, inf)
  static Range non_negative() { return {0.0, Range{}.hi, true, true}; }    // [0, inf)
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range probability() { return closed(0.0, 1.0); }                 // [0, 1]
  static Range at_least(double lo) { return {lo, Range{}.hi, true, true}; }
  static Range greater_than(double lo) { return {lo, Range{}.hi, false, true}; }
  static Range half_open(double lo, double hi) { return {lo, hi, true, false}; }  // [lo, hi)
  static Range left_open(double lo, double hi) { return {lo, hi, false, true}; }  // (lo, hi]

  bool contains(double v) const;
  std::string describe() const;  // "> 0", ">= 0", "in [0, 1]", "in [0, 90)"
};

// The 1-based position of `node` in `file`; `fallback` where the node has none (nulls, nodes built
// in code). yaml-cpp marks are 0-based.
SourceMark mark_of(const YAML::Node& node, const std::string& file, const SourceMark& fallback = {});

// Parses one YAML document. Syntax errors become InputError at yaml-cpp's line:col; an empty
// document or a second document (`---`) is an error too.
YAML::Node parse_document(const std::string& text, const std::string& file);
// Reads and parses a file (missing or unreadable file: InputError naming it). Marks use
// file.string() as label.
YAML::Node load_document(const std::filesystem::path& file);

class MapReader;

// One node of a document with the context for its error messages.
class Value {
 public:
  Value() = default;
  // `path` is the dotted name of the node (empty for a document's root). `key_mark` is used
  // where the node itself has no usable mark (a null value's mark points past it).
  Value(YAML::Node node, std::string file, std::string path, SourceMark key_mark = {});

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  SourceMark mark() const;

  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }

  // Throws InputError at this value: "<path>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

  double as_number(const Range& range = Range::any()) const;   // finite; rejects quoted strings
  std::int64_t as_integer(std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                          std::int64_t hi = std::numeric_limits<std::int64_t>::max()) const;
  std::uint64_t as_unsigned() const;                           // 0 .. 2^64-1 (seeds)
  bool as_bool() const;                                        // true / false only (YAML 1.2)
  std::string as_string() const;                               // any scalar; null is an error
  // Index of the scalar in `names`; otherwise an error listing them. `what` names the kind in
  // that error: "unknown <what> 'x' (valid: ...)" (e.g. "backend", "preset").
  std::size_t as_choice(const std::vector<std::string>& names, std::string_view what = "value") const;
  template <class E>
  E as_enum(std::initializer_list<std::pair<std::string_view, E>> options, std::string_view what = "value") const;

  // A sequence of integers, each in [lo, hi], none listed twice (a set written as a list; kept in
  // its order). An empty sequence is allowed, a null is not.
  std::vector<std::int64_t> as_distinct_integers(std::int64_t lo, std::int64_t hi) const;
  // A sequence of exactly n numbers, each in `range`.
  std::vector<double> as_numbers(std::size_t n, const Range& range = Range::any()) const;
  template <int N>
  Eigen::Matrix<double, N, 1> as_vector(const Range& range = Range::any()) const;
  // rows x cols matrix: a sequence of `rows` sequences of `cols` numbers, or a flat sequence of
  // rows*cols numbers in row-major order.
  Eigen::MatrixXd as_matrix(int rows, int cols) const;
  // [r, g, b], integers 0..255.
  std::array<std::uint8_t, 3> as_rgb() const;

  std::vector<Value> as_sequence() const;  // elements named path[i]; a null/empty one: none
  std::vector<Value> as_nonempty_sequence() const;
  MapReader as_map(std::initializer_list<std::string_view> valid_keys) const;
  MapReader as_map(std::vector<std::string> valid_keys) const;
  // As as_map, but a null/absent node reads as an empty mapping (optional sections).
  MapReader as_map_or_empty(std::initializer_list<std::string_view> valid_keys) const;
  MapReader as_map_or_empty(std::vector<std::string> valid_keys) const;
  // Throws unless the node is a mapping, without looking at its keys (a section handed on to
  // another parser).
  void expect_map() const;

 private:
  std::string scalar_for_number() const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  SourceMark key_mark_;
};

// Keyed access to a mapping. The constructor rejects duplicate keys and keys not in `valid_keys`
// (with a "did you mean" and the list of valid keys); getters record which keys were read.
class MapReader {
 public:
  MapReader(const Value& map, std::vector<std::string> valid_keys);
  MapReader(const Value& map, std::initializer_list<std::string_view> valid_keys);

  const Value& value() const { return map_; }
  SourceMark mark() const { return map_.mark(); }
  [[noreturn]] void fail(const std::string& message) const { map_.fail(message); }

  bool has(std::string_view key) const;                 // present (even if null)
  std::optional<Value> find(std::string_view key);      // present: the value, marked as read
  Value get(std::string_view key);                      // required: missing is an error at the map
  // As get; the error adds `hint` (what the key is for): "missing required key 'k' (<hint>)".
  Value get(std::string_view key, std::string_view hint);

  double number(std::string_view key, const Range& range = Range::any());
  double number_or(std::string_view key, double fallback, const Range& range = Range::any());
  std::int64_t integer_or(std::string_view key, std::int64_t fallback,
                          std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                          std::int64_t hi = std::numeric_limits<std::int64_t>::max());
  // As integer_or, for the int fields of settings structs (counts, sizes): [lo, hi] must fit an int.
  int int_or(std::string_view key, int fallback, int lo = std::numeric_limits<int>::min(),
             int hi = std::numeric_limits<int>::max());
  std::uint64_t unsigned_or(std::string_view key, std::uint64_t fallback);
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, const std::string& fallback);
  std::array<std::uint8_t, 3> rgb_or(std::string_view key, const std::array<std::uint8_t, 3>& fallback);
  template <int N>
  Eigen::Matrix<double, N, 1> vector_or(std::string_view key, const Eigen::Matrix<double, N, 1>& fallback,
                                        const Range& range = Range::any());

  // Present keys, in file order (for maps whose keys are data, e.g. per-field overrides).
  std::vector<std::string> present_keys() const;
  const std::vector<std::string>& valid_keys() const { return valid_; }
  // Throws if a present key was never read: it is valid in general but has no effect here
  // (e.g. `colour_resolution` next to explicit intrinsics).
  void finish() const;

 private:
  struct Entry {
    std::string key;
    Value value;
    bool read = false;
  };
  Entry* entry(std::string_view key);
  const Entry* entry(std::string_view key) const;

  Value map_;
  std::vector<std::string> valid_;
  std::vector<Entry> entries_;
};

// "did you mean 'x'? " when a valid name is within a small edit distance of `name`, else "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& valid);
// "a, b, c"
std::string join_names(const std::vector<std::string>& names);
// "unknown <what> 'name' (did you mean 'x'? valid: a, b, c)"
std::string unknown_name_message(std::string_view what, std::string_view name,
                                  const std::vector<std::string>& valid);

// ---- templates ----

template <class E>
E Value::as_enum(std::initializer_list<std::pair<std::string_view, E>> options, std::string_view what) const {
  const std::string s = as_string();
  std::vector<std::string> valid;
  for (const auto& o : options) {
    if (o.first == s) return o.second;
    valid.emplace_back(o.first);
  }
  fail(unknown_name_message(what, s, valid));
}

template <int N>
Eigen::Matrix<double, N, 1> Value::as_vector(const Range& range) const {
  const std::vector<double> v = as_numbers(N, range);
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

template <int N>
Eigen::Matrix<double, N, 1> MapReader::vector_or(std::string_view key, const Eigen::Matrix<double, N, 1>& fallback,
                                                 const Range& range) {
  if (auto v = find(key)) return v->template as_vector<N>(range);
  return fallback;
}

}  // namespace mvskel::core::yaml
