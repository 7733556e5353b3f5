// Rig maps: strict parsing and clear errors naming the file, line, joint or bone.
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "humans_fixtures.hpp"
#include "humans/human_model.hpp"
#include "mvskel/core/read_file.hpp"
#include "mvskel/sim/rig_map.hpp"

namespace mvskel::sim {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string valid_map_with(const std::string& from, const std::string& to) {
  std::string s = read_file(testing::kRigsDir + "cmu_bvh.yaml").value_or("");
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(RigMap, ShippedMapsParse) {
  for (const char* f : {"cmu_bvh.yaml", "boxing_toes.yaml"}) {
    const RigMap m = load_rig_map(testing::kRigsDir + f);
    EXPECT_FALSE(m.joints[index(Joint::Head)].bone.empty());
    EXPECT_GT(m.unit_scale_m, 0.0);
  }
  EXPECT_NEAR(load_rig_map(testing::kRigsDir + "cmu_bvh.yaml").unit_scale_m, 0.0254 / 0.45, 1e-6);
}

TEST(RigMap, UnknownJointNameIsAnErrorAtItsLine) {
  const std::string e = error_of([] { parse_rig_map(valid_map_with("  r_elbow: RightForeArm", "  r_elbo: RightForeArm"), "m.yaml"); });
  EXPECT_NE(e.find("m.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown joint name 'r_elbo'"), std::string::npos) << e;
}

TEST(RigMap, MissingJointIsNamed) {
  const std::string e = error_of([] { parse_rig_map(valid_map_with("  l_knee: LeftLeg\n", ""), "m.yaml"); });
  EXPECT_NE(e.find("joint 'l_knee' is not mapped"), std::string::npos) << e;
}

TEST(RigMap, UnknownKeyAndBadAxisAreErrors) {
  EXPECT_NE(error_of([] { parse_rig_map(valid_map_with("units_m:", "unit_m:"), "m.yaml"); }).find("unknown key 'unit_m'"), std::string::npos);
  EXPECT_NE(error_of([] { parse_rig_map(valid_map_with("up: +y", "up: y"), "m.yaml"); }).find("up must be one of"), std::string::npos);
  EXPECT_NE(error_of([] { parse_rig_map(valid_map_with("forward: +z", "forward: +y"), "m.yaml"); }).find("perpendicular"), std::string::npos);
}

TEST(RigMap, ReferenceFramesIsAWholeNumberOfFrames) {
  EXPECT_EQ(load_rig_map(testing::kRigsDir + "cmu_bvh.yaml").reference_frames, 1);
  EXPECT_EQ(load_rig_map(testing::kRigsDir + "boxing_toes.yaml").reference_frames, 0);
  for (const char* bad : {"-1", "1.5", "two"}) {
    const std::string e = error_of([&] { parse_rig_map(valid_map_with("reference_frames: 1", std::string("reference_frames: ") + bad), "m.yaml"); });
    EXPECT_NE(e.find("m.yaml:"), std::string::npos) << e;
    EXPECT_NE(e.find("reference_frames"), std::string::npos) << e;
  }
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

}  // namespace
}  // namespace mvskel::sim
