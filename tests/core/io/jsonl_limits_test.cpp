// The JSON-lines readers accept nothing silently: repeated keys, numbers past a double, values no
// sensor produces and lines past the documented limits are errors naming file:line; lines are read
// with a bound on their length, from files and from pipes.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "core/test_util.hpp"

namespace mvskel::core::io {
namespace {

namespace fs = std::filesystem;


std::string error_of(const std::function<void()>& f) { return core::test::input_error_of(f); }

const SourceMark kAt{"det.jsonl", 7, 0};
const std::string kDetection =
    R"({"camera_index":0,"camera_name":"k0","frame_index":3,"stamp_s":0.1,"skeletons":[{"confidence":0.9,)"
    R"("joints":{"head":{"p_camera_m":[0.5,-1,2],"uv_px":[1,2],"confidence":0.5,"valid":true},)"
    R"("neck":{"p_camera_m":[0,0,0],"uv_px":[0,0],"confidence":0,"valid":false}}}]})";

// The error of kDetection with `from` replaced by `to`.
std::string detection_error(const std::string& from, const std::string& to) {
  std::string s = kDetection;
  const std::size_t at = s.find(from);
  if (at == std::string::npos) return "test bug: '" + from + "' not in the line";
  s.replace(at, from.size(), to);
  return error_of([&] { parse_detection_line(s, kAt); });
}

TEST(JsonlStrictness, TheSampleLineIsValid) { EXPECT_EQ(error_of([] { parse_detection_line(kDetection, kAt); }), "no error"); }

TEST(JsonlStrictness, ARepeatedKeyIsAnErrorNamingItsPath) {
  EXPECT_EQ(detection_error("\"camera_index\":0,", "\"camera_index\":0,\"camera_index\":1,"),
            "det.jsonl:7: field 'camera_index' appears twice");
  EXPECT_EQ(detection_error("\"valid\":true", "\"valid\":true,\"valid\":false"),
            "det.jsonl:7: field 'skeletons[0].joints.head.valid' appears twice");
  EXPECT_EQ(detection_error("\"neck\":", "\"head\":"), "det.jsonl:7: field 'skeletons[0].joints.head' appears twice");
  // The same key in two different objects is not a repetition.
  EXPECT_EQ(detection_error("\"skeletons\":[", "\"skeletons\":[{\"confidence\":0.1,\"joints\":{}},"), "no error");
}

TEST(JsonlStrictness, ANumberPastADoubleIsAnInputErrorWithFileAndLine) {
  const std::string e = detection_error("[0.5,-1,2]", "[1e999,-1,2]");
  EXPECT_EQ(e.rfind("det.jsonl:7: not valid JSON: number overflow", 0), 0u) << e;
  EXPECT_EQ(e.find("[json.exception"), std::string::npos) << "nlohmann's prefix is not the user's business: " << e;
}

TEST(JsonlStrictness, CoordinatesAreBoundedPhysically) {
  EXPECT_EQ(detection_error("[0.5,-1,2]", "[1e308,1e308,1e308]"),
            "det.jsonl:7: field 'skeletons[0].joints.head.p_camera_m[0]': value 1e+308 out of range [-100.0, 100.0]");
  EXPECT_EQ(detection_error("[0.5,-1,2]", "[60,60,60]"),
            "det.jsonl:7: field 'skeletons[0].joints.head.p_camera_m': point [60,60,60] is farther than 100.0 m");
  EXPECT_EQ(detection_error("[0.5,-1,2]", "[0.5,-1,0]"),
            "det.jsonl:7: field 'skeletons[0].joints.head.p_camera_m': a valid joint needs z > 0");
  EXPECT_EQ(detection_error("[0,0,0]", "[0,0,-3]"), "no error") << "an invalid joint's point is not used";
  EXPECT_EQ(detection_error("[0,0,0]", "[0,0,-300]"),
            "det.jsonl:7: field 'skeletons[0].joints.neck.p_camera_m[2]': value -300 out of range [-100.0, 100.0]");
  EXPECT_EQ(detection_error("[1,2]", "[1,2e6]"),
            "det.jsonl:7: field 'skeletons[0].joints.head.uv_px[1]': value 2000000.0 out of range [-100000.0, 100000.0]");
  EXPECT_EQ(detection_error("\"stamp_s\":0.1", "\"stamp_s\":1e308"),
            "det.jsonl:7: field 'stamp_s': value 1e+308 out of range [0.0, 10000000000.0]");
  EXPECT_EQ(detection_error("\"stamp_s\":0.1", "\"stamp_s\":-1"),
            "det.jsonl:7: field 'stamp_s': value -1 out of range [0.0, 10000000000.0]");
}

TEST(JsonlStrictness, TrackLinesAreBoundedToo) {
  TrackFrame f;
  f.stamp_s = 2.0;
  f.tracks.resize(1);
  f.tracks[0].id = 1;
  f.tracks[0].joints[0].present = true;
  f.tracks[0].joints[0].p_world_m = {1, 2, 1.5};
  f.tracks[0].joints[0].cov_p_m2 = Eigen::Matrix3d::Identity() * 1e-3;
  const std::string ok = format_track_line(f);
  EXPECT_NO_THROW(parse_track_line(ok, kAt));
  f.tracks[0].joints[0].p_world_m = {1, 2, 2e4};
  EXPECT_EQ(error_of([&] { parse_track_line(format_track_line(f), kAt); }),
            "det.jsonl:7: field 'tracks[0].joints.head.p_world_m[2]': value 20000.0 out of range [-10000.0, 10000.0]");
  std::string dup = ok;
  dup.insert(dup.find("\"id\":1") + 6, ",\"id\":2");
  EXPECT_EQ(error_of([&] { parse_track_line(dup, kAt); }), "det.jsonl:7: field 'tracks[0].id' appears twice");
}

TEST(JsonlLimits, PeoplePerMessageAreLimited) {
  Detection d;
  d.camera_index = 0;
  d.skeletons.resize(JsonlLimits::kMaxSkeletonsPerDetection + 1);
  const std::string line = format_detection_line(d);
  EXPECT_LE(line.size(), JsonlLimits::kMaxDetectionLineBytes) << "the line limit leaves room for the people limit";
  EXPECT_EQ(error_of([&] { parse_detection_line(line, kAt); }),
            "det.jsonl:7: field 'skeletons': 513 entries, more than the limit of 512");
  d.skeletons.resize(JsonlLimits::kMaxSkeletonsPerDetection);
  EXPECT_NO_THROW(parse_detection_line(format_detection_line(d), kAt));
}

TEST(JsonlLimits, ALineLongerThanTheLimitIsRefusedWithoutReadingItWhole) {
  const core::test::ScratchDir scratch;
  const fs::path dir = scratch.path();
  {
    std::ofstream out(dir / "d.jsonl", std::ios::binary);
    out << kDetection << "\n\n" << std::string(JsonlLimits::kMaxDetectionLineBytes + 1, ' ') << "\n";
  }
  std::size_t read = 0;
  EXPECT_EQ(error_of([&] { for_each_detection(dir / "d.jsonl", [&](Detection&&, const SourceMark&) { ++read; }); }),
            (dir / "d.jsonl").string() + ":3: line longer than 2097152 bytes (the limit of this file kind)");
  EXPECT_EQ(read, 1u);
}

TEST(LineReader, GivesEveryLineWithItsNumberAndDropsLineEnds) {
  const core::test::ScratchDir scratch;
  const fs::path dir = scratch.path();
  {
    std::ofstream out(dir / "a.txt", std::ios::binary);
    out << "one\r\n\ntwo\n" << std::string(200000, 'x') << "\nlast without newline";
  }
  LineReader in(dir / "a.txt", 200000);
  std::string line;
  std::vector<std::pair<int, std::size_t>> got;
  std::vector<std::string> text;
  while (in.next(line)) {
    got.emplace_back(in.line_number(), line.size());
    text.push_back(line.size() < 100 ? line : "long");
  }
  EXPECT_EQ(text, (std::vector<std::string>{"one", "", "two", "long", "last without newline"}));
  EXPECT_EQ(got.back().first, 5);
  EXPECT_EQ(got[3].second, 200000u);
  EXPECT_NE(error_of([&] { LineReader(dir, 10); }).find("is a folder, not a file"), std::string::npos);
  EXPECT_NE(error_of([&] { LineReader(dir / "missing", 10); }).find("cannot open file"), std::string::npos);
}

TEST(LineReader, ReadsAPipeLineByLineWhileItIsWritten) {
  const core::test::ScratchDir scratch;
  const fs::path dir = scratch.path();
  const fs::path fifo = dir / "stream";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    std::ofstream out(fifo);
    for (int i = 0; i < 1000; ++i) out << "line " << i << "\n";
  });
  LineReader in(fifo, 64);
  std::string line;
  int n = 0;
  while (in.next(line)) EXPECT_EQ(line, "line " + std::to_string(n++));
  writer.join();
  EXPECT_EQ(n, 1000);
}

}  // namespace
}  // namespace mvskel::core::io
