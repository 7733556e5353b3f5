#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/core/io/rig_file.hpp"
#include "core/test_util.hpp"
#include "support/synthetic.hpp"

namespace mvskel::core::io {
namespace {

namespace fs = std::filesystem;
namespace synthetic = ::mvskel::test::synthetic;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::path(MVSKEL_BINARY_DIR) / "test_tmp" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::function<void()>& f) { return core::test::input_error_of(f); }

std::vector<Detection> sample_detections(double false_positives = 0.5) {
  synthetic::Walker p;
  p.velocity_mps = {0.5, 0.1};
  p.joint_valid = [](Joint j, double) { return j != Joint::LAnkle; };
  synthetic::Options o;
  o.duration_s = 0.5;
  o.false_positives_per_frame = false_positives;
  return synthetic::generate(synthetic::ring_rig(2), {p}, o);
}

TEST(DetectionJsonl, RoundTripIsExactAndByteIdentical) {
  for (const Detection& d : sample_detections()) {
    const std::string line = format_detection_line(d);
    const Detection back = parse_detection_line(line, {"x.jsonl", 1, 0});
    EXPECT_EQ(format_detection_line(back), line);
    ASSERT_EQ(back.skeletons.size(), d.skeletons.size());
    EXPECT_EQ(back.stamp_s, d.stamp_s);
    EXPECT_EQ(back.camera_name, d.camera_name);
    for (std::size_t s = 0; s < d.skeletons.size(); ++s) {
      EXPECT_EQ(back.skeletons[s].confidence, d.skeletons[s].confidence);
      for (int i = 0; i < kNumJoints; ++i) {
        EXPECT_EQ(back.skeletons[s].joints[i].p_camera_m, d.skeletons[s].joints[i].p_camera_m);
        EXPECT_EQ(back.skeletons[s].joints[i].uv_px, d.skeletons[s].joints[i].uv_px);
        EXPECT_EQ(back.skeletons[s].joints[i].valid, d.skeletons[s].joints[i].valid);
        EXPECT_EQ(back.skeletons[s].joints[i].confidence, d.skeletons[s].joints[i].confidence);
      }
    }
  }
  Detection d;
  d.skeletons.resize(1);
  d.skeletons[0].confidence = 0.8f;
  EXPECT_NE(format_detection_line(d).find("\"confidence\":0.8,"), std::string::npos) << "floats written short";
}

TEST(DetectionJsonl, MalformedLinesNameFileLineAndField) {
  const SourceMark at{"det.jsonl", 7, 0};
  const std::string ok = R"({"camera_index":0,"camera_name":"k0","frame_index":3,"stamp_s":0.1,"skeletons":[{"confidence":0.9,"joints":{"head":{"p_camera_m":[0,0,2],"uv_px":[1,2],"confidence":0.5,"valid":true}}}]})";
  EXPECT_NO_THROW(parse_detection_line(ok, at));
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return error_of([&] { parse_detection_line(s, at); });
  };
  EXPECT_EQ(with("\"stamp_s\":0.1", "\"stamp_s\":\"0.1\""), "det.jsonl:7: field 'stamp_s': expected a number");
  EXPECT_EQ(with("\"frame_index\":3,", ""), "det.jsonl:7: missing field 'frame_index'");
  EXPECT_EQ(with("[0,0,2]", "[0,0]"), "det.jsonl:7: field 'skeletons[0].joints.head.p_camera_m': expected an array of 3 numbers");
  EXPECT_EQ(with("[0,0,2]", "[0,0,-1]"), "det.jsonl:7: field 'skeletons[0].joints.head.p_camera_m': a valid joint needs z > 0");
  EXPECT_NE(with("\"head\"", "\"nose\"").find("det.jsonl:7: field 'skeletons[0].joints': unknown joint name 'nose'"), std::string::npos);
  EXPECT_EQ(with("\"valid\":true", "\"valid\":true,\"extra\":1"), "det.jsonl:7: unknown field 'skeletons[0].joints.head.extra'");
  EXPECT_EQ(with("\"confidence\":0.9", "\"confidence\":1.5"),
            "det.jsonl:7: field 'skeletons[0].confidence': value 1.5 out of range [0.0, 1.0]");
  EXPECT_NE(error_of([&] { parse_detection_line("{not json", at); }).find("det.jsonl:7: not valid JSON"), std::string::npos);
}

// The folder's files other than `keep` (a temporary left behind would show up here).
std::vector<std::string> other_files(const fs::path& dir, const std::string& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  return out;
}

TEST(DetectionJsonl, FileReaderCountsLinesAndWriterIsAtomic) {
  const fs::path dir = temp_dir("jsonl");
  const auto dets = sample_detections();
  write_detections(dir / "d.jsonl", dets);
  EXPECT_TRUE(other_files(dir, "d.jsonl").empty());
  const auto back = read_detections(dir / "d.jsonl");
  ASSERT_EQ(back.size(), dets.size());
  {
    std::ofstream out(dir / "d.jsonl", std::ios::app);
    out << "\n{\"camera_index\": 0}\n";
  }
  EXPECT_EQ(error_of([&] { read_detections(dir / "d.jsonl"); }),
            (dir / "d.jsonl").string() + ":" + std::to_string(dets.size() + 2) + ": missing field 'camera_name'");
  {
    AtomicLineWriter w(dir / "d.jsonl");
    w.write_line("partial");
  }  // not committed: the old file stays as it was, and no temp file is left
  EXPECT_TRUE(other_files(dir, "d.jsonl").empty());
  std::ifstream in(dir / "d.jsonl");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, format_detection_line(dets[0]));
}

TEST(RigFile, RoundTripKeepsNamesPosesAndIntrinsics) {
  const fs::path dir = temp_dir("rig");
  CameraRig rig = synthetic::ring_rig(3);
  rig.cameras[1].calib.colour.distortion.k1 = 0.05;
  write_rig_file(dir / "rig.yaml", rig);
  const CameraRig back = read_rig_file(dir / "rig.yaml");
  ASSERT_EQ(back.cameras.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(back.cameras[c].name, rig.cameras[c].name);
    EXPECT_LT((back.cameras[c].T_world_colour.matrix() - rig.cameras[c].T_world_colour.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(back.cameras[c].calib.colour.fx_px, rig.cameras[c].calib.colour.fx_px);
    EXPECT_EQ(back.cameras[c].calib.colour.width_px, rig.cameras[c].calib.colour.width_px);
  }
  EXPECT_EQ(back.cameras[1].calib.colour.distortion.k1, 0.05);
}

TEST(RigFile, BadFilesAreInputErrorsNamingFileAndCamera) {
  const fs::path dir = temp_dir("rig_bad");
  const auto write = [&](const std::string& text) {
    std::ofstream(dir / "r.yaml") << "%YAML:1.0\n---\n" << text;
    return error_of([&] { read_rig_file(dir / "r.yaml"); });
  };
  const std::string T = "      T_world_colour: !!opencv-matrix\n         rows: 4\n         cols: 4\n         dt: d\n"
                        "         data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n";
  const std::string f = (dir / "r.yaml").string();
  EXPECT_EQ(write("cameras:\n   -\n      name: a\n" + T), "no error");
  EXPECT_EQ(write("cameras:\n   -\n      name: a\n"), f + ":5:7: cameras[0]: missing required key 'T_world_colour' (the colour camera's pose in the world, a 4x4 !!opencv-matrix)");
  EXPECT_EQ(write("cameras:\n   -\n      name: a\n" + T + "   -\n      name: a\n" + T), f + ":12:13: cameras[1].name: duplicate camera name 'a'");
  EXPECT_EQ(write("cameras:\n   -\n      name: a\n      colour: 3\n" + T), f + ":6:7: unknown key 'colour' in cameras[0] (did you mean 'colour_K'? valid keys: name, T_world_colour, colour_width_px, colour_height_px, colour_K, colour_distortion)");
  std::string scaled = T;
  scaled.replace(scaled.find("[1,"), 3, "[2,");
  EXPECT_NE(write("cameras:\n   -\n      name: a\n" + scaled).find(f + ":6:23: cameras[0].T_world_colour: "), std::string::npos);
  EXPECT_EQ(write("cameras: []\n"), f + ":3:10: cameras: expected a non-empty sequence");
  EXPECT_EQ(write("nothing: 1\n"), f + ":3:1: unknown key 'nothing' (valid keys: cameras)");
  EXPECT_EQ(write("- 1\n- 2\n"), f + ":3:1: expected a mapping (key: value lines), got a sequence");
  // Names are folder names of a rendered run (name_problem), poses finite and on this planet.
  EXPECT_EQ(write("cameras:\n   -\n      name: " + std::string(65, 'a') + "\n" + T),
            f + ":5:13: cameras[0].name: name of 65 characters is longer than 64");
  EXPECT_EQ(write("cameras:\n   -\n      name: \"a/b\"\n" + T),
            f + ":5:13: cameras[0].name: name 'a/b' may hold only letters, digits, '_', '-' and '.'");
  std::string nan = T;
  nan.replace(nan.find("0, 0, 0, 1]"), 11, "0, .Nan, 0, 1]");
  EXPECT_EQ(write("cameras:\n   -\n      name: a\n" + nan), f + ":10:56: cameras[0].T_world_colour.data[13]: expected a finite number, got '.Nan'");
  std::string far = T;
  far.replace(far.find("1, 0, 0, 0, 0, 1"), 16, "1, 0, 0, 2e4, 0, 1");
  EXPECT_EQ(write("cameras:\n   -\n      name: a\n" + far),
            f + ":6:23: cameras[0].T_world_colour: the camera is farther than 10000 m from the world origin");
}

// Found by fuzz_rig_file: OpenCV's FileStorage parser never returns on these files (the first
// one minimised to 20 bytes); the strict YAML reader names them (ctest's timeout is the guard).
TEST(RigFile, FilesOpenCVsParserHangsOnAreInputErrors) {
  const fs::path dir = temp_dir("rig_hang");
  static const char kWithNuls[] = "%YAML:1.0\n---\0\0ameras:\n   -\n      name: C0\n";
  for (const std::string& text : {std::string("%YAML:1.\n---L:.\n--\n-"), std::string(kWithNuls, sizeof kWithNuls - 1)}) {
    std::ofstream(dir / "r.yaml", std::ios::binary) << text;
    const std::string e = error_of([&] { read_rig_file(dir / "r.yaml"); });
    EXPECT_EQ(e.rfind((dir / "r.yaml").string() + ":", 0), 0u) << e;
  }
}

TEST(NameRule, CamerasAndPeopleAreNamedLikeFolders) {
  EXPECT_FALSE(name_problem("C0"));
  EXPECT_FALSE(name_problem("kinect_2.left-a"));
  EXPECT_FALSE(name_problem(std::string(kMaxNameBytes, 'x')));
  EXPECT_TRUE(name_problem(std::string(kMaxNameBytes + 1, 'x')));
  for (const char* bad : {"", ".", "..", "a b", "a/b", "k\xc3\xa9"}) EXPECT_TRUE(name_problem(bad)) << bad;
}

}  // namespace
}  // namespace mvskel::core::io
