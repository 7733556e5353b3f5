#include "mvskel/core/yaml/reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "mvskel/core/io/read_file.hpp"

namespace mvskel::core::yaml {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string type_name(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing (null)";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a sequence";
  if (n.IsMap()) return "a mapping";
  return "an unknown node";
}

// A scalar the user wrote as a string ("30", '30', !!str 30) is not a number: YAML says so and
// a quoted number in a scene file is usually a mistake worth pointing out.
bool is_explicit_string(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

// YAML's .inf / .nan (any case, signed) and the inf / nan that from_chars reads: numbers, but
// none that an input value may take, and worth saying so rather than "expected a number".
bool is_non_finite_literal(std::string_view v) {
  if (!v.empty() && (v.front() == '-' || v.front() == '+')) v.remove_prefix(1);
  if (!v.empty() && v.front() == '.') v.remove_prefix(1);
  std::string lower;
  for (const char c : v) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "inf" || lower == "nan" || lower == "infinity";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// How deep a document may nest. mvskel's files need fewer than 10 levels (a scene's
// cameras[i].model.colour.distortion is 5); yaml-cpp recurses once per level and gives up at 2000
// with "bad file" at a position past the document, so the depth is checked before it parses.
constexpr int kMaxNestingDepth = 64;

// The first place in `text` nested deeper than kMaxNestingDepth, or nothing. Counts block levels
// (distinct indentations, and each "- " that opens a sequence entry on a line) and flow levels
// ('[' and '{' outside quotes and comments); block scalars (| and >) are skipped. It is a bound on
// the depth, not a YAML parser: a document it lets through is parsed (and checked) by yaml-cpp.
std::optional<SourceMark> too_deep(const std::string& text, const std::string& file) {
  std::vector<int> indents;            // indentation of the open block levels
  int flow = 0;                        // open '[' and '{'
  char quote = 0;                      // inside a quoted scalar: its quote character
  int block_scalar_indent = -1;        // inside a | or > scalar: the indentation of its key's line
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view line(text.data() + pos, eol - pos);
    ++line_no;
    pos = eol + 1;
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string_view::npos) continue;  // blank lines say nothing about structure
    const int indent = static_cast<int>(first);
    if (block_scalar_indent >= 0) {
      if (indent > block_scalar_indent) continue;  // the scalar's text
      block_scalar_indent = -1;
    }
    std::size_t i = first;
    int depth_here = 0;
    if (flow == 0 && quote == 0) {
      if (line[i] == '#') continue;
      while (!indents.empty() && indents.back() > indent) indents.pop_back();
      if (indents.empty() || indents.back() < indent) indents.push_back(indent);
      // "- - - x": each dash opens one more level on the same line.
      while (i + 1 < line.size() && line[i] == '-' && line[i + 1] == ' ') {
        ++depth_here;
        i = line.find_first_not_of(' ', i + 1);
        if (i == std::string_view::npos) i = line.size();
        if (static_cast<int>(indents.size()) + depth_here > kMaxNestingDepth)
          return SourceMark{file, line_no, static_cast<int>(i) + 1};
      }
    }
    const int block = static_cast<int>(indents.size()) + depth_here;
    if (block > kMaxNestingDepth) return SourceMark{file, line_no, indent + 1};
    for (; i < line.size(); ++i) {
      const char c = line[i];
      if (quote) {
        if (c == '\\' && quote == '"') ++i;
        else if (c == quote) quote = 0;
        continue;
      }
      if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) break;
      if (c == '"' || c == '\'') {
        if (i == 0 || std::string_view(" \t[{,:-").find(line[i - 1]) != std::string_view::npos) quote = c;
        continue;
      }
      if (c == '[' || c == '{') {
        if (block + ++flow > kMaxNestingDepth) return SourceMark{file, line_no, static_cast<int>(i) + 1};
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    // "key: |" or "key: >-": the lines indented below it are text, whatever they hold.
    if (flow == 0 && quote == 0 && line.find_last_of("|>") != std::string_view::npos) {
      const std::string_view tail = line.substr(0, line.find(" #"));
      const std::size_t bar = tail.find_last_of("|>");  // none when the '|' or '>' was in the comment
      if (bar != std::string_view::npos && tail.find_first_not_of("+-0123456789 \t", bar + 1) == std::string_view::npos &&
          (bar == 0 || tail[bar - 1] == ' '))
        block_scalar_indent = indent;
    }
  }
  return std::nullopt;
}

}  // namespace

// ---- Range ----

bool Range::contains(double v) const {
  const bool lo_ok = lo_inclusive ? v >= lo : v > lo;
  const bool hi_ok = hi_inclusive ? v <= hi : v < hi;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) return "a finite number";
  if (hi_inf) return std::string(lo_inclusive ? ">= " : "> ") + format_number(lo);
  if (lo_inf) return std::string(hi_inclusive ? "<= " : "< ") + format_number(hi);
  return std::string("in ") + (lo_inclusive ? "[" : "(") + format_number(lo) + ", " + format_number(hi) +
         (hi_inclusive ? "]" : ")");
}

// ---- documents ----

SourceMark mark_of(const YAML::Node& node, const std::string& file, const SourceMark& fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark m = node.Mark();
  if (m.is_null() || m.line < 0) return fallback;
  return {file, m.line + 1, m.column + 1};
}

namespace {

// Where a document starts and where its first node is; the rest of its events are ignored.
class DocumentProbe : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { node(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { node(mark); }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { node(mark); }
  void OnMapEnd() override {}

  YAML::Mark start;
  std::optional<YAML::Mark> first_node;

 private:
  void node(const YAML::Mark& mark) {
    if (!first_node) first_node = mark;
  }
};

// Where a second document of `text` starts, or nothing. yaml-cpp 0.7's LoadAll loops forever on a
// token its document parser does not consume (a lone ',' at the top level: jbeder/yaml-cpp#1040,
// fixed upstream in 0.8 by PR #1319), so the documents are walked here and the walk ends at the
// second one, or at one that did not move the parser. This parses the first document a second
// time (after YAML::Load): yaml-cpp installs no node builder for its Parser, and these files are
// a few kB.
std::optional<YAML::Mark> second_document_mark(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentProbe first;
  if (!parser.HandleNextDocument(first)) return std::nullopt;
  DocumentProbe second;
  if (!parser.HandleNextDocument(second)) return std::nullopt;
  const YAML::Mark at = second.first_node.value_or(second.start);
  const YAML::Mark prev = first.first_node.value_or(first.start);
  // A "document" at the very place the first one was found is the parser stuck on a token.
  if (at.pos == prev.pos) throw YAML::ParserException(at, "unexpected token here (not the start of a value)");
  return at;
}

}  // namespace

YAML::Node parse_document(const std::string& text, const std::string& file) {
  if (auto deep = too_deep(text, file))
    throw InputError(*deep, "nested more than " + std::to_string(kMaxNestingDepth) +
                                " levels deep (mvskel's files need fewer than 10; the parser would recurse once a level)");
  YAML::Node first;
  std::optional<YAML::Mark> second_at;
  try {
    first = YAML::Load(text);
    second_at = second_document_mark(text);
  } catch (const YAML::DeepRecursion& e) {
    // What the scan above does not count (e.g. nesting through aliases) still stops here.
    throw InputError({file, e.mark.line + 1, e.mark.column + 1},
                     "nested too deeply for the YAML parser (it stops at " + std::to_string(e.depth()) + " levels)");
  } catch (const YAML::ParserException& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1}, "YAML error: " + e.msg);
  }
  if (!first.IsDefined() || first.IsNull()) throw InputError({file, 1, 1}, "the file is empty");
  if (second_at)
    throw InputError({file, second_at->line + 1, second_at->column + 1}, "only one YAML document is allowed ('---' starts a second)");
  return first;
}

YAML::Node load_document(const std::filesystem::path& file) {
  const std::optional<std::string> text = io::read_file(file);
  if (!text) throw InputError({file.string()}, "cannot open the file (does it exist and is it readable?)");
  return parse_document(*text, file.string());
}

// ---- Value ----

Value::Value(YAML::Node node, std::string file, std::string path, SourceMark key_mark)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), key_mark_(std::move(key_mark)) {
  if (key_mark_.file.empty()) key_mark_.file = file_;
}

SourceMark Value::mark() const {
  // A null value's mark points at the next token, so blame the key instead.
  if (is_null()) return key_mark_;
  return mark_of(node_, file_, key_mark_);
}

void Value::fail(const std::string& message) const {
  throw InputError(mark(), path_.empty() ? message : path_ + ": " + message);
}

std::string Value::scalar_for_number() const {
  if (!node_.IsScalar()) fail("expected a number, got " + type_name(node_));
  if (is_explicit_string(node_)) fail("expected a number, got the string \"" + node_.Scalar() + "\" (remove the quotes)");
  return node_.Scalar();
}

double Value::as_number(const Range& range) const {
  std::string s = scalar_for_number();
  if (is_non_finite_literal(s)) fail("expected a finite number, got '" + s + "'");
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  double x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(x) || v.empty())
    fail("expected a number, got '" + s + "'");
  if (!range.contains(x)) fail("must be " + range.describe() + ", got " + s);
  return x;
}

std::int64_t Value::as_integer(std::int64_t lo, std::int64_t hi) const {
  std::string s = scalar_for_number();
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  std::int64_t x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec == std::errc::result_out_of_range) fail("integer out of range: " + s);
  if (ec != std::errc() || end != v.data() + v.size() || v.empty()) fail("expected an integer, got '" + s + "'");
  if (x < lo || x > hi) {
    std::string bounds;
    if (lo != std::numeric_limits<std::int64_t>::min() && hi != std::numeric_limits<std::int64_t>::max())
      bounds = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    else if (lo != std::numeric_limits<std::int64_t>::min())
      bounds = ">= " + std::to_string(lo);
    else
      bounds = "<= " + std::to_string(hi);
    fail("must be " + bounds + ", got " + s);
  }
  return x;
}

std::uint64_t Value::as_unsigned() const {
  const std::string s = scalar_for_number();
  std::uint64_t x = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec == std::errc::result_out_of_range) fail("integer out of range (0 .. 2^64-1): " + s);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    fail("expected a non-negative integer, got '" + s + "'");
  return x;
}

bool Value::as_bool() const {
  if (node_.IsScalar() && !is_explicit_string(node_)) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("expected true or false, got " + type_name(node_));
}

std::string Value::as_string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + type_name(node_));
  return node_.Scalar();
}

std::size_t Value::as_choice(const std::vector<std::string>& names, std::string_view what) const {
  const std::string s = as_string();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == s) return i;
  fail(unknown_name_message(what, s, names));
}

std::vector<std::int64_t> Value::as_distinct_integers(std::int64_t lo, std::int64_t hi) const {
  if (!node_.IsSequence()) fail("expected a sequence of integers, got " + type_name(node_));
  std::vector<std::int64_t> out;
  for (const Value& e : as_sequence()) {
    const std::int64_t v = e.as_integer(lo, hi);
    if (std::find(out.begin(), out.end(), v) != out.end()) e.fail(std::to_string(v) + " is listed twice");
    out.push_back(v);
  }
  return out;
}

std::vector<double> Value::as_numbers(std::size_t n, const Range& range) const {
  if (!node_.IsSequence() || node_.size() != n)
    fail("expected a sequence of " + std::to_string(n) + " numbers, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) + " elements" : type_name(node_)));
  std::vector<double> out;
  for (const Value& e : as_sequence()) out.push_back(e.as_number(range));
  return out;
}

Eigen::MatrixXd Value::as_matrix(int rows, int cols) const {
  const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
  if (!node_.IsSequence()) fail("expected a " + shape + " matrix (a sequence of rows), got " + type_name(node_));
  Eigen::MatrixXd m(rows, cols);
  const std::vector<Value> items = as_sequence();
  if (static_cast<int>(items.size()) == rows * cols && (items.empty() || items.front().is_scalar())) {
    for (int i = 0; i < rows * cols; ++i) m(i / cols, i % cols) = items[static_cast<std::size_t>(i)].as_number();
    return m;
  }
  if (static_cast<int>(items.size()) != rows)
    fail("expected a " + shape + " matrix: " + std::to_string(rows) + " rows of " + std::to_string(cols) +
         " numbers, got " + std::to_string(items.size()) + " elements");
  for (int r = 0; r < rows; ++r) {
    const std::vector<double> row = items[static_cast<std::size_t>(r)].as_numbers(static_cast<std::size_t>(cols));
    for (int c = 0; c < cols; ++c) m(r, c) = row[static_cast<std::size_t>(c)];
  }
  return m;
}

std::array<std::uint8_t, 3> Value::as_rgb() const {
  if (!node_.IsSequence() || node_.size() != 3)
    fail("expected a colour [r, g, b] with integers 0..255, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) + " elements" : type_name(node_)));
  std::array<std::uint8_t, 3> rgb{};
  const std::vector<Value> items = as_sequence();
  for (std::size_t i = 0; i < 3; ++i) rgb[i] = static_cast<std::uint8_t>(items[i].as_integer(0, 255));
  return rgb;
}

std::vector<Value> Value::as_sequence() const {
  if (is_null()) return {};
  if (!node_.IsSequence()) fail("expected a sequence, got " + type_name(node_));
  std::vector<Value> out;
  std::size_t i = 0;
  for (const auto& e : node_) {
    out.emplace_back(e, file_, path_ + "[" + std::to_string(i) + "]", mark());
    ++i;
  }
  return out;
}

std::vector<Value> Value::as_nonempty_sequence() const {
  std::vector<Value> out = as_sequence();
  if (out.empty()) fail("expected a non-empty sequence");
  return out;
}

MapReader Value::as_map(std::initializer_list<std::string_view> valid_keys) const { return MapReader(*this, valid_keys); }

MapReader Value::as_map(std::vector<std::string> valid_keys) const { return MapReader(*this, std::move(valid_keys)); }

MapReader Value::as_map_or_empty(std::initializer_list<std::string_view> valid_keys) const {
  return as_map_or_empty(std::vector<std::string>(valid_keys.begin(), valid_keys.end()));
}

MapReader Value::as_map_or_empty(std::vector<std::string> valid_keys) const {
  if (is_null()) return MapReader(Value(YAML::Node(YAML::NodeType::Map), file_, path_, mark()), std::move(valid_keys));
  return MapReader(*this, std::move(valid_keys));
}

void Value::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping (key: value lines), got " + type_name(node_));
}

// ---- MapReader ----

MapReader::MapReader(const Value& map, std::initializer_list<std::string_view> valid_keys)
    : MapReader(map, std::vector<std::string>(valid_keys.begin(), valid_keys.end())) {}

MapReader::MapReader(const Value& map, std::vector<std::string> valid_keys) : map_(map), valid_(std::move(valid_keys)) {
  map_.expect_map();
  for (const auto& kv : map_.node()) {
    const SourceMark key_mark = mark_of(kv.first, map_.file(), map_.mark());
    if (!kv.first.IsScalar()) throw InputError(key_mark, child_path(map_.path(), "?") + ": keys must be plain names");
    const std::string key = kv.first.Scalar();
    const std::string path = child_path(map_.path(), key);
    for (const Entry& e : entries_)
      if (e.key == key)
        throw InputError(key_mark, "duplicate key '" + key + "'" +
                                       (map_.path().empty() ? std::string() : " in " + map_.path()) +
                                       " (first at line " + std::to_string(e.value.mark().line) + ")");
    if (std::find(valid_.begin(), valid_.end(), key) == valid_.end()) {
      const std::string where = map_.path().empty() ? std::string() : " in " + map_.path();
      throw InputError(key_mark, "unknown key '" + key + "'" + where + " (" + did_you_mean(key, valid_) +
                                     "valid keys: " + join_names(valid_) + ")");
    }
    entries_.push_back({key, Value(kv.second, map_.file(), path, key_mark), false});
  }
}

MapReader::Entry* MapReader::entry(std::string_view key) {
  for (Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

const MapReader::Entry* MapReader::entry(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

bool MapReader::has(std::string_view key) const { return entry(key) != nullptr; }

std::optional<Value> MapReader::find(std::string_view key) {
  if (Entry* e = entry(key)) {
    e->read = true;
    return e->value;
  }
  return std::nullopt;
}

Value MapReader::get(std::string_view key) {
  if (auto v = find(key)) return *v;
  fail("missing required key '" + std::string(key) + "'");
}

Value MapReader::get(std::string_view key, std::string_view hint) {
  if (auto v = find(key)) return *v;
  fail("missing required key '" + std::string(key) + "' (" + std::string(hint) + ")");
}

double MapReader::number(std::string_view key, const Range& range) { return get(key).as_number(range); }

double MapReader::number_or(std::string_view key, double fallback, const Range& range) {
  if (auto v = find(key)) return v->as_number(range);
  return fallback;
}

std::int64_t MapReader::integer_or(std::string_view key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
  if (auto v = find(key)) return v->as_integer(lo, hi);
  return fallback;
}

int MapReader::int_or(std::string_view key, int fallback, int lo, int hi) {
  return static_cast<int>(integer_or(key, fallback, lo, hi));
}

std::uint64_t MapReader::unsigned_or(std::string_view key, std::uint64_t fallback) {
  if (auto v = find(key)) return v->as_unsigned();
  return fallback;
}

bool MapReader::boolean_or(std::string_view key, bool fallback) {
  if (auto v = find(key)) return v->as_bool();
  return fallback;
}

std::string MapReader::string(std::string_view key) { return get(key).as_string(); }

std::string MapReader::string_or(std::string_view key, const std::string& fallback) {
  if (auto v = find(key)) return v->as_string();
  return fallback;
}

std::array<std::uint8_t, 3> MapReader::rgb_or(std::string_view key, const std::array<std::uint8_t, 3>& fallback) {
  if (auto v = find(key)) return v->as_rgb();
  return fallback;
}

std::vector<std::string> MapReader::present_keys() const {
  std::vector<std::string> keys;
  for (const Entry& e : entries_) keys.push_back(e.key);
  return keys;
}

void MapReader::finish() const {
  for (const Entry& e : entries_)
    if (!e.read) throw InputError(e.value.mark(), e.value.path() + ": has no effect here");
}

// ---- names ----

std::string did_you_mean(std::string_view name, const std::vector<std::string>& valid) {
  // Keys carry their unit (rate_hz, offset_s, size_m): a key without its suffix is the likeliest slip.
  for (const auto& v : valid)
    if (v.size() > name.size() + 1 && v.compare(0, name.size(), name) == 0 && v[name.size()] == '_' &&
        v.find('_', name.size() + 1) == std::string::npos)
      return "did you mean '" + v + "'? ";
  std::size_t best = std::string::npos;
  const std::string* best_name = nullptr;
  for (const auto& v : valid) {
    const std::size_t d = edit_distance(name, v);
    if (d < best) {
      best = d;
      best_name = &v;
    }
  }
  // Within two edits, and not more than a third of the name: a typo, not a different word.
  if (best_name && best <= 2 && best * 3 <= std::max<std::size_t>(name.size(), 3))
    return "did you mean '" + *best_name + "'? ";
  return "";
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string unknown_name_message(std::string_view what, std::string_view name, const std::vector<std::string>& valid) {
  return "unknown " + std::string(what) + " '" + std::string(name) + "' (" + did_you_mean(name, valid) +
         "valid: " + join_names(valid) + ")";
}

}  // namespace mvskel::core::yaml
