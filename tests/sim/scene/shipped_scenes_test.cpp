// The scenes shipped in scenes/: all load, and each is what scenes/README.md says it is.
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "mvskel/core/io/read_file.hpp"
#include "mvskel/sim/scene/coverage.hpp"
#include "scene_test_util.hpp"

namespace mvskel::sim::scene {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(MVSKEL_SOURCE_DIR) / "scenes";

std::string slurp(const std::filesystem::path& p) {
  return core::io::read_file(p).value_or("");
}

// Loads a shipped scene. The rig mapping files scenes/rigs/*.yaml come from the humans module; on
// a branch without them, rig_map paths are pointed at the test fixture instead, so that everything
// else in the scene is still checked.
Scene load_shipped(const std::string& name) {
  const std::filesystem::path file = kScenes / name;
  if (std::filesystem::exists(kScenes / "rigs" / "cmu_bvh.yaml") && std::filesystem::exists(kScenes / "rigs" / "boxing_toes.yaml"))
    return load_scene(file);
  std::string text = slurp(file);
  const std::string fixture = (test::fixtures_dir() / "rigs" / "test_rig.yaml").string();
  for (const std::string rig : {"rigs/cmu_bvh.yaml", "rigs/boxing_toes.yaml"})
    for (std::size_t at = text.find(rig); at != std::string::npos; at = text.find(rig, at)) text.replace(at, rig.size(), fixture);
  return parse_scene(text, file.string(), kScenes);
}

TEST(ShippedScenes, EverySceneFileLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kScenes)) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_NO_THROW(load_shipped(e.path().filename().string())) << e.path();
  }
  EXPECT_GE(n, 7);
}

TEST(ShippedScenes, DefaultIsFourCornerKinectsAndTwoPeople) {
  const Scene s = load_shipped("default.yaml");
  EXPECT_EQ(s.duration_s, 10.0);
  ASSERT_EQ(s.cameras.size(), 4u);
  EXPECT_EQ(s.people.size(), 2u);
  for (const auto& c : s.cameras) {
    const Eigen::Vector3d p = c.T_world_colour.translation();
    EXPECT_GT(std::abs(p.x()), 2.0) << c.name;  // in a corner of the 5 x 5 m room...
    EXPECT_GT(std::abs(p.y()), 2.0) << c.name;
    EXPECT_GT(p.z(), 2.0) << c.name;             // ...high up
    EXPECT_EQ(c.calib.colour.width_px, 960);
  }
  EXPECT_EQ(scene::cameras_seeing(s, {0, 0, 1.3}), 4);
  for (const auto& p : s.people) EXPECT_EQ(p.motion.clip.parent_path().filename(), "BVH");
}

TEST(ShippedScenes, PaperNetworksAreSubsetsOfTheFourCameraOneWithC0First) {
  const Scene four = load_shipped("paper_4cam.yaml");
  ASSERT_EQ(four.cameras.size(), 4u);
  std::map<std::string, core::Isometry3> poses;
  for (const auto& c : four.cameras) poses[c.name] = c.T_world_colour;
  for (const auto& [file, count] : {std::pair{"paper_2cam.yaml", 2u}, std::pair{"paper_1cam.yaml", 1u}}) {
    const Scene s = load_shipped(file);
    ASSERT_EQ(s.cameras.size(), count) << file;
    EXPECT_EQ(s.cameras[0].name, "C0") << file;
    for (const auto& c : s.cameras) {
      ASSERT_TRUE(poses.count(c.name)) << file << ": " << c.name;
      EXPECT_EQ(c.T_world_colour.matrix(), poses[c.name].matrix()) << file << ": " << c.name;
      EXPECT_EQ(c.clock.offset_s, four.cameras[*four.true_rig().find(c.name)].clock.offset_s);
    }
    // Same person, motion, duration and seed.
    EXPECT_EQ(s.duration_s, four.duration_s);
    EXPECT_EQ(s.seed, four.seed);
    ASSERT_EQ(s.people.size(), 1u);
    EXPECT_EQ(s.people[0].motion.clip, four.people[0].motion.clip);
    EXPECT_EQ(s.people[0].placement.xy_m, four.people[0].placement.xy_m);
  }
}

TEST(ShippedScenes, FivePeopleCrossingAndCiTiny) {
  const Scene five = load_shipped("five_people.yaml");
  EXPECT_EQ(five.people.size(), 5u);
  EXPECT_EQ(five.cameras.size(), 4u);
  const Scene crossing = load_shipped("crossing.yaml");
  ASSERT_EQ(crossing.people.size(), 2u);
  for (const auto& p : crossing.people) EXPECT_GE(p.placement.path.size(), 2u) << p.name;
  // They walk in opposite directions on lanes close enough to hide each other.
  const auto& a = crossing.people[0].placement.path;
  const auto& b = crossing.people[1].placement.path;
  EXPECT_LT((a.front().xy_m - b.back().xy_m).norm(), 1.0);
  EXPECT_LT((a.back().xy_m - b.front().xy_m).norm(), 1.0);
  const Scene tiny = load_shipped("ci_tiny.yaml");
  EXPECT_EQ(tiny.cameras.size(), 2u);
  EXPECT_EQ(tiny.people.size(), 1u);
  EXPECT_EQ(tiny.duration_s, 2.0);
}

}  // namespace
}  // namespace mvskel::sim::scene
