// The strict YAML reader: each kind of bad value is an InputError at the value's line and column.
#include <gtest/gtest.h>

#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::core::yaml {
namespace {

// The error thrown by `f`, or "" if none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Value root(const std::string& text) { return Value(parse_document(text, "t.yaml"), "t.yaml", ""); }

TEST(YamlReader, NumbersIntegersBoolsStringsWithDefaults) {
  MapReader r = root("a: 1.5\nb: -3\nc: true\nd: hello\ne: 1e-3\nf: +2\n").as_map({"a", "b", "c", "d", "e", "f", "g"});
  EXPECT_EQ(r.number("a"), 1.5);
  EXPECT_EQ(r.integer_or("b", 0), -3);
  EXPECT_TRUE(r.boolean_or("c", false));
  EXPECT_EQ(r.string("d"), "hello");
  EXPECT_EQ(r.number("e"), 1e-3);
  EXPECT_EQ(r.number("f"), 2.0);
  EXPECT_EQ(r.number_or("g", 7.0), 7.0);  // absent: the default
  EXPECT_FALSE(r.has("g"));
  EXPECT_NO_THROW(r.finish());
}

TEST(YamlReader, WrongTypesPointAtTheValue) {
  EXPECT_EQ(error_of([] { root("a: 1\nrate: fast\n").as_map({"a", "rate"}).number("rate"); }),
            "t.yaml:2:7: rate: expected a number, got 'fast'");
  EXPECT_EQ(error_of([] { root("rate: \"30\"\n").as_map({"rate"}).number("rate"); }),
            "t.yaml:1:7: rate: expected a number, got the string \"30\" (remove the quotes)");
  EXPECT_EQ(error_of([] { root("n: 1.5\n").as_map({"n"}).integer_or("n", 0); }),
            "t.yaml:1:4: n: expected an integer, got '1.5'");
  EXPECT_EQ(error_of([] { root("on: yes\n").as_map({"on"}).boolean_or("on", false); }),
            "t.yaml:1:5: on: expected true or false, got 'yes'");
  EXPECT_EQ(error_of([] { root("s: [1, 2]\n").as_map({"s"}).string("s"); }),
            "t.yaml:1:4: s: expected a string, got a sequence");
  // A null value has no position of its own: the key's is used.
  EXPECT_EQ(error_of([] { root("x: 1\nrate:\ny: 2\n").as_map({"x", "rate", "y"}).number("rate"); }),
            "t.yaml:2:1: rate: expected a number, got nothing (null)");
  // Infinities and NaNs are numbers to YAML, but no input value may take one.
  EXPECT_EQ(error_of([] { root("a: .inf\n").as_map({"a"}).number("a"); }), "t.yaml:1:4: a: expected a finite number, got '.inf'");
  EXPECT_EQ(error_of([] { root("a: -.INF\n").as_map({"a"}).number("a"); }), "t.yaml:1:4: a: expected a finite number, got '-.INF'");
  EXPECT_EQ(error_of([] { root("a: .nan\n").as_map({"a"}).number("a"); }), "t.yaml:1:4: a: expected a finite number, got '.nan'");
  EXPECT_EQ(error_of([] { root("a: nan\n").as_map({"a"}).number("a"); }), "t.yaml:1:4: a: expected a finite number, got 'nan'");
}

TEST(YamlReader, RangesAreCheckedAndDescribed) {
  EXPECT_EQ(error_of([] { root("p: 1.5\n").as_map({"p"}).number("p", Range::probability()); }),
            "t.yaml:1:4: p: must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of([] { root("r: 0\n").as_map({"r"}).number("r", Range::positive()); }),
            "t.yaml:1:4: r: must be > 0, got 0");
  EXPECT_EQ(error_of([] { root("r: -1\n").as_map({"r"}).number("r", Range::non_negative()); }),
            "t.yaml:1:4: r: must be >= 0, got -1");
  EXPECT_EQ(error_of([] { root("i: 300\n").as_map({"i"}).integer_or("i", 0, 0, 255); }),
            "t.yaml:1:4: i: must be in [0, 255], got 300");
  EXPECT_TRUE(Range::half_open(0, 1).contains(0));
  EXPECT_FALSE(Range::half_open(0, 1).contains(1));
  EXPECT_EQ(Range::half_open(0, 90).describe(), "in [0, 90)");
  EXPECT_FALSE(Range::left_open(0, 1).contains(0));
  EXPECT_TRUE(Range::left_open(0, 1).contains(1));
  EXPECT_EQ(error_of([] { root("s: 0\n").as_map({"s"}).number("s", Range::left_open(0, 10)); }),
            "t.yaml:1:4: s: must be in (0, 10], got 0");
}

TEST(YamlReader, IntFieldsAreRangeChecked) {
  MapReader r = root("n: 12\nbig: 3000000000\nlow: 0\n").as_map({"n", "big", "low", "absent"});
  EXPECT_EQ(r.int_or("n", 0, 1, 15), 12);
  EXPECT_EQ(r.int_or("absent", 8, 1, 15), 8);
  // Past an int: an error, not a wrapped value.
  EXPECT_EQ(error_of([&] { r.int_or("big", 0); }), "t.yaml:2:6: big: must be in [-2147483648, 2147483647], got 3000000000");
  EXPECT_EQ(error_of([&] { r.int_or("low", 3, 1, 15); }), "t.yaml:3:6: low: must be in [1, 15], got 0");
}

TEST(YamlReader, DistinctIntegersNameTheBadOrRepeatedElement) {
  EXPECT_EQ(root("w: [30, 10, 40]\n").as_map({"w"}).get("w").as_distinct_integers(1, 100),
            (std::vector<std::int64_t>{30, 10, 40}));
  EXPECT_TRUE(root("w: []\n").as_map({"w"}).get("w").as_distinct_integers(1, 100).empty());
  EXPECT_EQ(error_of([] { root("w: [30, 30]\n").as_map({"w"}).get("w").as_distinct_integers(1, 100); }),
            "t.yaml:1:9: w[1]: 30 is listed twice");
  EXPECT_EQ(error_of([] { root("w: [30, 0]\n").as_map({"w"}).get("w").as_distinct_integers(1, 100); }),
            "t.yaml:1:9: w[1]: must be in [1, 100], got 0");
  EXPECT_EQ(error_of([] { root("w: [30, x]\n").as_map({"w"}).get("w").as_distinct_integers(1, 100); }),
            "t.yaml:1:9: w[1]: expected an integer, got 'x'");
  EXPECT_EQ(error_of([] { root("w: 30\n").as_map({"w"}).get("w").as_distinct_integers(1, 100); }),
            "t.yaml:1:4: w: expected a sequence of integers, got '30'");
  EXPECT_EQ(error_of([] { root("w:\n").as_map({"w"}).get("w").as_distinct_integers(1, 100); }),
            "t.yaml:1:1: w: expected a sequence of integers, got nothing (null)");
}

TEST(YamlReader, UnknownKeysListTheValidOnesWithASuggestion) {
  EXPECT_EQ(error_of([] { root("rate_hz: 30\nofset_s: 0.1\n").as_map({"rate_hz", "offset_s"}); }),
            "t.yaml:2:1: unknown key 'ofset_s' (did you mean 'offset_s'? valid keys: rate_hz, offset_s)");
  EXPECT_EQ(error_of([] { root("clock:\n  zzz: 1\n").as_map({"clock"}).get("clock").as_map({"rate_hz"}); }),
            "t.yaml:2:3: unknown key 'zzz' in clock (valid keys: rate_hz)");
}

TEST(YamlReader, DuplicateKeysAreErrors) {
  EXPECT_EQ(error_of([] { root("a: 1\nb: 2\na: 3\n").as_map({"a", "b"}); }),
            "t.yaml:3:1: duplicate key 'a' (first at line 1)");
}

TEST(YamlReader, MissingRequiredKeyPointsAtTheMapping) {
  EXPECT_EQ(error_of([] { root("x: 1\npose:\n  up: [0, 0, 1]\n").as_map({"x", "pose"}).get("pose").as_map({"position", "up"}).get("position"); }),
            "t.yaml:3:3: pose: missing required key 'position'");
  EXPECT_EQ(error_of([] { root("pose:\n  up: [0, 0, 1]\n").as_map({"pose"}).get("pose").as_map({"position", "up"}).get("position", "the camera centre, m"); }),
            "t.yaml:2:3: pose: missing required key 'position' (the camera centre, m)");
}

TEST(YamlReader, VectorsMatricesColoursAndEnums) {
  MapReader r = root("v: [1, 2, 3]\nm: [[1, 0], [0, 1]]\nf: [1, 2, 3, 4]\nc: [10, 20, 255]\ne: full\n")
                    .as_map({"v", "m", "f", "c", "e"});
  EXPECT_EQ(r.get("v").as_vector<3>(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r.get("m").as_matrix(2, 2), Eigen::Matrix2d::Identity());
  Eigen::Matrix2d f;
  f << 1, 2, 3, 4;
  EXPECT_EQ(r.get("f").as_matrix(2, 2), f);  // flat, row-major
  EXPECT_EQ(r.get("c").as_rgb(), (std::array<std::uint8_t, 3>{10, 20, 255}));
  enum class Res { Qhd, Full };
  EXPECT_EQ(r.get("e").as_enum<Res>({{"qhd", Res::Qhd}, {"full", Res::Full}}), Res::Full);

  EXPECT_EQ(error_of([] { root("v: [1, 2]\n").as_map({"v"}).get("v").as_vector<3>(); }),
            "t.yaml:1:4: v: expected a sequence of 3 numbers, got 2 elements");
  EXPECT_EQ(error_of([] { root("c: [10, 20, 256]\n").as_map({"c"}).get("c").as_rgb(); }),
            "t.yaml:1:13: c[2]: must be in [0, 255], got 256");
  EXPECT_EQ(error_of([] { root("e: ful\n").as_map({"e"}).get("e").as_choice({"qhd", "full"}); }),
            "t.yaml:1:4: e: unknown value 'ful' (did you mean 'full'? valid: qhd, full)");
  // The kind of name, where the caller gives it.
  EXPECT_EQ(error_of([] { root("b: darknet\n").as_map({"b"}).get("b").as_choice({"simulated", "cnn"}, "backend"); }),
            "t.yaml:1:4: b: unknown backend 'darknet' (valid: simulated, cnn)");
  EXPECT_EQ(error_of([] { root("e: ful\n").as_map({"e"}).get("e").as_enum<Res>({{"qhd", Res::Qhd}, {"full", Res::Full}}, "resolution"); }),
            "t.yaml:1:4: e: unknown resolution 'ful' (did you mean 'full'? valid: qhd, full)");
  EXPECT_EQ(error_of([] { root("m: [[1, 0], [0]]\n").as_map({"m"}).get("m").as_matrix(2, 2); }),
            "t.yaml:1:13: m[1]: expected a sequence of 2 numbers, got 1 elements");
}

TEST(YamlReader, FinishRejectsKeysThatHadNoEffect) {
  MapReader r = root("preset: a\nextra: 1\n").as_map({"preset", "extra"});
  r.string("preset");
  EXPECT_EQ(error_of([&] { r.finish(); }), "t.yaml:2:8: extra: has no effect here");
}

TEST(YamlReader, OptionalSectionsReadAsEmptyMaps) {
  MapReader r = root("a: 1\n").as_map({"a", "section"});
  MapReader section = r.find("section").value_or(Value()).as_map_or_empty({"x"});
  EXPECT_EQ(section.number_or("x", 4.0), 4.0);
  EXPECT_EQ(error_of([] { root("section: 3\n").as_map({"section"}).get("section").as_map_or_empty({"x"}); }),
            "t.yaml:1:10: section: expected a mapping (key: value lines), got '3'");
  // Checked as a mapping without reading its keys (a section that another parser reads later).
  EXPECT_NO_THROW(root("cnn: {anything: 1}\n").as_map({"cnn"}).get("cnn").expect_map());
  EXPECT_EQ(error_of([] { root("cnn: [1]\n").as_map({"cnn"}).get("cnn").expect_map(); }),
            "t.yaml:1:6: cnn: expected a mapping (key: value lines), got a sequence");
}

TEST(YamlReader, SyntaxErrorsEmptyAndMultipleDocuments) {
  EXPECT_EQ(error_of([] { parse_document("a: [1, 2\nb: 3\n", "t.yaml"); }),
            "t.yaml:2:2: YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(error_of([] { parse_document("a: 1\n  b: 2\n", "t.yaml"); }), "t.yaml:2:4: YAML syntax error: illegal map value");
  EXPECT_EQ(error_of([] { parse_document("", "t.yaml"); }), "t.yaml:1:1: the file is empty");
  EXPECT_EQ(error_of([] { parse_document("# nothing but a comment\n", "t.yaml"); }), "t.yaml:1:1: the file is empty");
  EXPECT_EQ(error_of([] { parse_document("a: 1\n---\nb: 2\n", "t.yaml"); }),
            "t.yaml:3:1: only one YAML document is allowed ('---' starts a second)");
  EXPECT_NE(error_of([] { load_document("/nonexistent/scene.yaml"); }).find("/nonexistent/scene.yaml: cannot open"),
            std::string::npos);
}

// Found by fuzz/scene_fuzz.cpp: yaml-cpp 0.7's LoadAll never returns on a token its document
// parser does not consume; the reader names the token instead (ctest's timeout is the guard).
TEST(YamlReader, AStrayTokenAtTheTopIsASyntaxErrorNotAHang) {
  for (const char* text : {",", ", a\n", ", hein}\n, m", "#nir:\n  , o"}) {
    const std::string e = error_of([&] { parse_document(text, "t.yaml"); });
    EXPECT_NE(e.find("t.yaml:"), std::string::npos) << text << ": " << e;
    EXPECT_NE(e.find("YAML syntax error: unexpected token here"), std::string::npos) << text << ": " << e;
  }
  // Found by fuzz_calibration: a '>' or '|' only in a line's comment is no block scalar (the depth
  // scan read before the line's start).
  EXPECT_EQ(error_of([] { parse_document("a: 1 # x>\nb: 2\n", "t.yaml"); }), "");
  // A second document after a first one is still named as such, not taken for a stuck parser.
  EXPECT_EQ(error_of([] { parse_document("a: 1\n---\n---\nb: 2\n", "t.yaml"); }).substr(0, 9), "t.yaml:3:");
}

// Deep nesting: yaml-cpp recurses once a level and, past its own limit, says only "bad file" at a
// place after the document; the reader names the first line past its limit and says why.
TEST(YamlReader, NestingTooDeepNamesTheLineAndSaysWhy) {
  std::string flow = "a: ";
  for (int i = 0; i < 10000; ++i) flow += "[";
  EXPECT_EQ(error_of([&] { parse_document(flow + "\n", "t.yaml"); }),
            "t.yaml:1:67: nested more than 64 levels deep (mvskel's files need fewer than 10; the parser would "
            "recurse once a level)");
  std::string block = "top:\n";
  for (int i = 1; i < 100; ++i) block += std::string(static_cast<std::size_t>(2 * i), ' ') + "k" + std::to_string(i) + ":\n";
  const std::string e = error_of([&] { parse_document(block, "t.yaml"); });
  EXPECT_EQ(e.rfind("t.yaml:65:", 0), 0u) << e;
  EXPECT_NE(e.find("nested more than 64 levels deep"), std::string::npos) << e;
  std::string dashes = "x:\n";
  for (int i = 0; i < 100; ++i) dashes += "- ";
  dashes += "1\n";
  EXPECT_NE(error_of([&] { parse_document(dashes, "t.yaml"); }).find("t.yaml:2:"), std::string::npos);
  // Brackets in quoted strings, comments and block scalars are text, not nesting.
  std::string text = "s: \"" + std::string(200, '[') + "\"\nc: 1 # " + std::string(200, '{') + "\nb: |\n  " +
                     std::string(200, '[') + "\nn: [[1, 2], [3]]\n";
  EXPECT_EQ(error_of([&] { parse_document(text, "t.yaml"); }), "");
  // 60 levels, within the limit, parse.
  std::string ok = "a: ";
  for (int i = 0; i < 60; ++i) ok += "[";
  for (int i = 0; i < 60; ++i) ok += "]";
  EXPECT_EQ(error_of([&] { parse_document(ok + "\n", "t.yaml"); }), "");
}

TEST(YamlReader, SequencesNameTheirElements) {
  const std::vector<Value> items = root("xs:\n  - 1\n  - oops\n").as_map({"xs"}).get("xs").as_sequence();
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[1].path(), "xs[1]");
  EXPECT_EQ(error_of([&] { items[1].as_number(); }), "t.yaml:3:5: xs[1]: expected a number, got 'oops'");
  EXPECT_EQ(error_of([] { root("xs: []\n").as_map({"xs"}).get("xs").as_nonempty_sequence(); }),
            "t.yaml:1:5: xs: expected a non-empty sequence");
}

TEST(YamlReader, DidYouMeanOnlyForNearMisses) {
  EXPECT_EQ(did_you_mean("rate_hx", {"rate_hz", "offset_s"}), "did you mean 'rate_hz'? ");
  EXPECT_EQ(did_you_mean("colour", {"rate_hz", "offset_s"}), "");
  // A key without its unit suffix.
  EXPECT_EQ(did_you_mean("rate", {"rate_hz", "offset_s"}), "did you mean 'rate_hz'? ");
  EXPECT_EQ(did_you_mean("size", {"size_m", "wall_height_m"}), "did you mean 'size_m'? ");
}

}  // namespace
}  // namespace mvskel::core::yaml
