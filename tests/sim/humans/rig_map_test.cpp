// Rig maps: strict parsing and clear errors naming the file, line, joint or bone.
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "humans/human_model.hpp"
#include "humans_fixtures.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/sim/humans/rig_map.hpp"

namespace mvskel::sim::humans {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string valid_map_with(const std::string& from, const std::string& to) {
  std::string s = core::io::read_file(testing::kRigsDir + "cmu_bvh.yaml").value_or("");
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The error of parsing cmu_bvh.yaml with `from` replaced by `to`, labelled m.yaml.
std::string error_with(const std::string& from, const std::string& to) {
  const std::string text = valid_map_with(from, to);
  return error_of([&] { parse_rig_map(text, "m.yaml"); });
}

TEST(RigMap, ShippedMapsParse) {
  for (const char* f : {"cmu_bvh.yaml", "boxing_toes.yaml"}) {
    const RigMap m = load_rig_map(testing::kRigsDir + f);
    EXPECT_FALSE(m.joints[core::index(core::Joint::Head)].bone.empty());
    EXPECT_GT(m.unit_scale_m, 0.0);
  }
  for (const char* f : {"animation_with_skeleton.yaml", "simple_skin.yaml"})
    EXPECT_FALSE(load_rig_map(testing::kFixtureRigs + f).face_bone.empty()) << f;
  const RigMap cmu = load_rig_map(testing::kRigsDir + "cmu_bvh.yaml");
  EXPECT_NEAR(cmu.unit_scale_m, 0.0254 / 0.45, 1e-6);
  EXPECT_EQ(cmu.up_clip, Eigen::Vector3d::UnitY());
  EXPECT_EQ(cmu.forward_clip, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(cmu.joints[core::index(core::Joint::RKnee)].bone, "RightLeg");
  EXPECT_EQ(cmu.joints[core::index(core::Joint::RKnee)].offset_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(cmu.joints[core::index(core::Joint::Head)].bone, "Head");
  EXPECT_EQ(cmu.joints[core::index(core::Joint::Head)].offset_m, Eigen::Vector3d(0.10, 0.0, 0.02));
  EXPECT_EQ(cmu.face_bone, "Head");
  EXPECT_EQ(cmu.face_offsets_m[2], Eigen::Vector3d(0.085, -0.032, 0.055));  // right_eye
  ASSERT_TRUE(cmu.l_toe.has_value());
  EXPECT_EQ(cmu.l_toe->bone, "EndSite_LeftToeBase");
}

TEST(RigMap, EntriesKeepTheirLineAndColumn) {
  const RigMap m = parse_rig_map(core::io::read_file(testing::kRigsDir + "cmu_bvh.yaml").value(), "m.yaml");
  const auto at = [](const core::SourceMark& s) {
    return s.file + ":" + std::to_string(s.line) + ":" + std::to_string(s.column);
  };
  EXPECT_EQ(at(m.joints[core::index(core::Joint::RKnee)].mark), "m.yaml:24:11");  // `r_knee: RightLeg`
  EXPECT_EQ(at(m.joints[core::index(core::Joint::Head)].mark), "m.yaml:13:9");    // `head: {bone: Head, ...}`
  EXPECT_EQ(at(m.face_mark), "m.yaml:39:3");
  EXPECT_EQ(at(m.l_toe->mark), "m.yaml:48:10");
}

TEST(RigMap, UnknownJointNameIsAnErrorAtItsLine) {
  const std::string e = error_with("  r_elbow: RightForeArm", "  r_elbo: RightForeArm");
  EXPECT_NE(e.find("m.yaml:18:3: joints: unknown joint name 'r_elbo' (did you mean 'r_elbow'? valid: head, neck, r_shoulder,"),
            std::string::npos) << e;
}

TEST(RigMap, MissingJointIsNamed) {
  EXPECT_EQ(error_with("  l_knee: LeftLeg\n", ""), "m.yaml:13:3: joints: joint 'l_knee' is not mapped (all 15 joints need a bone)");
}

TEST(RigMap, JointMappedTwiceIsAnErrorAtTheSecond) {
  EXPECT_EQ(error_with("  l_knee: LeftLeg\n", "  l_knee: LeftLeg\n  l_knee: RightLeg\n"),
            "m.yaml:28:3: joints: joint 'l_knee' is mapped twice (first at line 27)");
}

TEST(RigMap, UnknownKeyAndBadAxisAreErrors) {
  EXPECT_EQ(error_with("units_m:", "unit_m:"),
            "m.yaml:5:1: unknown key 'unit_m' (did you mean 'units_m'? valid keys: units_m, up, forward, "
            "reference_frames, joints, face, landmarks)");
  EXPECT_EQ(error_with("up: +y", "up: y"), "m.yaml:6:5: up: unknown axis 'y' (did you mean '+y'? valid: +x, -x, +y, -y, +z, -z)");
  EXPECT_EQ(error_with("forward: +z", "forward: +y"), "m.yaml:7:10: forward: must be perpendicular to up, got +y with up +y");
  EXPECT_EQ(error_with("  r_knee: RightLeg", "  r_knee: [RightLeg]"),
            "m.yaml:24:11: joints.r_knee: expected a bone name or {bone: <name>, offset_m: [f, l, u]}, got a sequence");
  EXPECT_EQ(error_with("  r_knee: RightLeg", "  r_knee: {bone: RightLeg, offset: [0, 0, 0]}"),
            "m.yaml:24:28: unknown key 'offset' in joints.r_knee (did you mean 'offset_m'? valid keys: bone, offset_m)");
  EXPECT_EQ(error_with("  r_knee: RightLeg", "  r_knee: {bone: RightLeg, offset_m: [0, 0]}"),
            "m.yaml:24:38: joints.r_knee.offset_m: expected a sequence of 3 numbers, got 2 elements");
}

TEST(RigMap, MissingKeysAndBadNumbersAreErrors) {
  EXPECT_EQ(error_with("forward: +z", "# no forward"), "m.yaml:5:1: missing required key 'forward' (the clip axis the rest pose faces)");
  EXPECT_EQ(error_with("units_m: 0.056444", "units_m: 0"), "m.yaml:5:10: units_m: must be > 0, got 0");
  EXPECT_EQ(error_with("units_m: 0.056444", "units_m: -0.01"), "m.yaml:5:10: units_m: must be > 0, got -0.01");
  EXPECT_EQ(error_with("  bone: Head\n  nose:", "  bone: Head\n  bone: Head\n  nose:"),
            "m.yaml:40:3: duplicate key 'bone' in face (first at line 39)");
  EXPECT_EQ(error_with("  bone: Head\n  nose:", "  bone: Head\n  mouth: [0, 0, 0]\n  nose:"),
            "m.yaml:40:3: unknown key 'mouth' in face (valid keys: bone, nose, left_eye, right_eye, left_ear, right_ear)");
  EXPECT_EQ(error_with("  nose: [0.100, 0.000, 0.020]\n", ""), "m.yaml:39:3: face: missing required key 'nose'");
  EXPECT_EQ(error_with("  bone: Head\n  nose:", "  nose:"), "m.yaml:39:3: face: missing required key 'bone'");
  EXPECT_EQ(error_with("  nose: [0.100, 0.000, 0.020]", "  nose: [0.100, near, 0.020]"),
            "m.yaml:40:17: face.nose[1]: expected a number, got 'near'");
  EXPECT_EQ(error_with("  head_top: EndSite_Head", "  head_top: \"\""), "m.yaml:46:13: landmarks.head_top: expected a bone name, got an empty string");
}

TEST(RigMap, ReferenceFramesIsAWholeNumberOfFrames) {
  EXPECT_EQ(load_rig_map(testing::kRigsDir + "cmu_bvh.yaml").reference_frames, 1);
  EXPECT_EQ(load_rig_map(testing::kRigsDir + "boxing_toes.yaml").reference_frames, 0);
  EXPECT_EQ(parse_rig_map(valid_map_with("reference_frames: 1", "reference_frames: 1000"), "m.yaml").reference_frames, 1000);
  EXPECT_EQ(error_with("reference_frames: 1", "reference_frames: -1"), "m.yaml:10:19: reference_frames: must be in [0, 1000], got -1");
  EXPECT_EQ(error_with("reference_frames: 1", "reference_frames: 1001"), "m.yaml:10:19: reference_frames: must be in [0, 1000], got 1001");
  EXPECT_EQ(error_with("reference_frames: 1", "reference_frames: 1.5"), "m.yaml:10:19: reference_frames: expected an integer, got '1.5'");
  EXPECT_EQ(error_with("reference_frames: 1", "reference_frames: two"), "m.yaml:10:19: reference_frames: expected an integer, got 'two'");
}

TEST(RigMap, MalformedYamlIsAnErrorAtItsPosition) {
  const std::string e = error_with("  r_knee: RightLeg", "  r_knee: [RightLeg");
  EXPECT_EQ(e.rfind("m.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  EXPECT_EQ(error_of([] { parse_rig_map("- a\n- b\n", "m.yaml"); }), "m.yaml:1:1: expected a mapping (key: value lines), got a sequence");
}

TEST(RigMap, BoneMissingFromTheClipNamesBoneJointFileAndLine) {
  const std::string path = std::string(MVSKEL_BINARY_DIR) + "/rig_bad_bone.yaml";
  {
    std::ofstream out(path);
    out << valid_map_with("r_knee: RightLeg", "r_knee: RightLegg");
  }
  PersonSpec spec = testing::cmu_person();
  spec.motion.rig_map = path;
  const std::string e = error_of([&] { make_human(spec); });
  EXPECT_NE(e.find("rig_bad_bone.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("bone 'RightLegg' (joint r_knee)"), std::string::npos) << e;
  EXPECT_NE(e.find("01_01.bvh"), std::string::npos) << e;
}

TEST(RigMap, MissingClipIsAnErrorAtThePersonsMark) {
  PersonSpec spec = testing::cmu_person();
  spec.motion.clip = "/nonexistent/walk.bvh";
  const std::string e = error_of([&] { make_human(spec); });
  EXPECT_NE(e.find("scene.yaml:12:5"), std::string::npos) << e;
  EXPECT_NE(e.find("/nonexistent/walk.bvh"), std::string::npos) << e;
}

TEST(RigMap, ChosenByBonesWhenTheSceneGivesNone) {
  PersonSpec spec = testing::boxing_person();
  spec.motion.rig_map.clear();
  const Human h = make_human(spec);
  EXPECT_NE(h.model->rig.file.string().find("boxing_toes.yaml"), std::string::npos);
}

TEST(RigMap, AClipNoShippedMapFitsAsksForOneAndSkipsTheLandmarkFile) {
  PersonSpec spec = testing::cmu_person();
  spec.motion.clip = testing::kModelsDir + "glTF2/simple_skin/simple_skin.gltf";
  spec.motion.rig_map.clear();
  const std::string e = error_of([&] { make_human(spec); });
  EXPECT_NE(e.find("scene.yaml:12:5: no rig map in"), std::string::npos) << e;
  EXPECT_NE(e.find("give motion.rig_map"), std::string::npos) << e;
  EXPECT_EQ(e.find("human_zae_landmarks.yaml"), std::string::npos) << "the landmark file is not a rig map: " << e;
}

}  // namespace
}  // namespace mvskel::sim::humans
