// Bodies: the mannequin is closed and outward-facing, stays around its bones over whole clips,
// scales with height, carries labels and colours; rigged assets load and skin.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "humans/human_model.hpp"
#include "humans_fixtures.hpp"
#include "mvskel/core/io/read_file.hpp"

namespace mvskel::sim::humans {
namespace {

using testing::cmu_person;

// Every undirected edge is used by exactly two triangles, once in each direction (closed and
// consistently oriented).
void expect_closed(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) ++directed[{mesh.indices[t + e], mesh.indices[t + (e + 1) % 3]}];
  int bad = 0;
  for (const auto& [edge, n] : directed) {
    const auto it = directed.find({edge.second, edge.first});
    if (n != 1 || it == directed.end() || it->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0);
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    v += m.positions_m[m.indices[t]].cast<double>().dot(
             m.positions_m[m.indices[t + 1]].cast<double>().cross(m.positions_m[m.indices[t + 2]].cast<double>())) / 6.0;
  return v;
}

double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double u = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

TEST(Mannequin, IsClosedOutwardAndWithinTheTriangleBudget) {
  const Human h = make_human(cmu_person());
  const TriangleMesh& rest = h.model->body.rest;
  expect_closed(rest);
  EXPECT_GE(rest.triangle_count(), 3000u);
  EXPECT_LE(rest.triangle_count(), 8000u);
  // Overlapping closed pieces: the signed volume sums theirs, positive when all face outwards.
  EXPECT_GT(signed_volume(rest), 0.03);
  EXPECT_LT(signed_volume(rest), 0.15);
  for (const core::BodyPart p : rest.parts) EXPECT_NE(p, core::BodyPart::None);
}

// Over a whole clip the skinned mesh stays closed (same topology) and every vertex stays within
// a bound of one of the bones that move it: no vertex is torn off by the skinning.
TEST(Mannequin, SkinnedVerticesStayNearTheirBonesOverAWholeClip) {
  const Human h = make_human(testing::boxing_person());
  const HumanModel& m = *h.model;
  const Skeleton& sk = m.clip.skeleton;
  TriangleMesh mesh;
  BonePose pose;
  double worst = 0;
  for (double t = 0; t < m.clip.duration_s; t += 0.25) {
    pose_mesh(h, t, mesh);
    pose_bones(m, t, pose);
    for (std::size_t v = 0; v < mesh.positions_m.size(); ++v) {
      double best = 1e9;
      const SkinInfluence& inf = m.body.influence[v];
      for (int k = 0; k < 4; ++k) {
        if (inf.weight[k] <= 0) continue;
        const int b = m.body.skin_bones[inf.bone[k]];
        const Eigen::Vector3d a = carried_point(pose, b, Eigen::Vector3d::Zero());
        for (int c = 0; c < sk.size(); ++c)
          if (sk.parent[c] == b)
            best = std::min(best, segment_distance(mesh.positions_m[v].cast<double>(), a, carried_point(pose, c, Eigen::Vector3d::Zero())));
      }
      worst = std::max(worst, best);
    }
  }
  EXPECT_LT(worst, 0.30);
  expect_closed(mesh);
}

TEST(Mannequin, ScalesWithHeightAndGirth) {
  PersonSpec spec = cmu_person();
  spec.body.height_m = 1.60;
  const Human small = make_human(spec);
  spec.body.height_m = 1.90;
  const Human tall = make_human(spec);
  const auto extent = [](const TriangleMesh& m) {
    float lo = 1e9f, hi = -1e9f;
    for (const auto& p : m.positions_m) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
    return hi - lo;
  };
  // Rest poses are T-poses standing on the floor: the mesh's height is the person's.
  EXPECT_NEAR(extent(small.model->body.rest), 1.60, 0.08);
  EXPECT_NEAR(extent(tall.model->body.rest), 1.90, 0.10);
  spec.body.girth = 1.4;
  const Human wide = make_human(spec);
  EXPECT_GT(signed_volume(wide.model->body.rest), 1.5 * signed_volume(tall.model->body.rest));
}

TEST(Mannequin, WearsTheAppearanceColours) {
  PersonSpec spec = cmu_person();
  spec.appearance.shirt = {200, 10, 10};
  const Human h = make_human(spec);
  const TriangleMesh& m = h.model->body.rest;
  int torso = 0, red = 0;
  for (std::size_t v = 0; v < m.parts.size(); ++v)
    if (m.parts[v] == core::BodyPart::Torso) ++torso, red += m.colours[v] == spec.appearance.shirt;
  EXPECT_GT(torso, 100);
  EXPECT_EQ(red, torso);
}

TEST(PoseMesh, ReusesTheBuffers) {
  const Human h = make_human(cmu_person());
  TriangleMesh mesh;
  pose_mesh(h, 0.0, mesh);
  const auto* p = mesh.positions_m.data();
  const auto* i = mesh.indices.data();
  pose_mesh(h, 1.0, mesh);
  EXPECT_EQ(p, mesh.positions_m.data());
  EXPECT_EQ(i, mesh.indices.data());
  for (const auto& n : mesh.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-4f);
}

TEST(AssetBody, FbxFixtureSkinsWithItsOwnWeights) {
  PersonSpec spec;
  spec.motion.clip = testing::kModelsDir + "FBX/animation_with_skeleton.fbx";
  spec.motion.rig_map = testing::kFixtureRigs + "animation_with_skeleton.yaml";
  spec.body.kind = BodyKind::Asset;
  const Human h = make_human(spec);
  EXPECT_NEAR(describe(h).clip_key_rate_hz, 24.0, 1e-9);
  EXPECT_EQ(h.model->body.rest.positions_m.size(), 2464u);
  TriangleMesh a, b;
  pose_mesh(h, 0.0, a);
  pose_mesh(h, 0.4, b);
  double moved = 0;
  for (std::size_t v = 0; v < a.positions_m.size(); ++v) {
    ASSERT_TRUE(a.positions_m[v].allFinite());
    moved = std::max<double>(moved, (a.positions_m[v] - b.positions_m[v]).norm());
  }
  EXPECT_GT(moved, 1e-3);  // the bones animate the skin
}

TEST(AssetBody, GltfFixtureLoadsItsRotationOnlyAnimation) {
  PersonSpec spec;
  spec.motion.clip = testing::kModelsDir + "glTF2/simple_skin/simple_skin.gltf";
  spec.motion.rig_map = testing::kFixtureRigs + "simple_skin.yaml";
  spec.body.kind = BodyKind::Asset;
  const Human h = make_human(spec);
  EXPECT_NEAR(describe(h).clip_duration_s, 5.5, 1e-9);
  const core::PersonPose p0 = pose_at(h, 0.0), p1 = pose_at(h, 1.5);
  EXPECT_GT((p0.p_world_m[core::index(core::Joint::Head)] - p1.p_world_m[core::index(core::Joint::Head)]).norm(), 1e-3);
  EXPECT_LT((p0.p_world_m[core::index(core::Joint::RAnkle)] - p1.p_world_m[core::index(core::Joint::RAnkle)]).norm(),
            1e-9);
}

}  // namespace
}  // namespace mvskel::sim::humans

namespace mvskel::sim::humans {
namespace {

PersonSpec zae_person() {
  PersonSpec spec = testing::cmu_person();
  spec.body.kind = BodyKind::Human;
  spec.body.max_triangles = 6000;
  return spec;
}

TEST(HumanZaeBody, IsSimplifiedToTheBudgetAndLabelled) {
  const Human h = make_human(zae_person());
  const TriangleMesh& rest = h.model->body.rest;
  EXPECT_LE(rest.triangle_count(), 6000u);
  EXPECT_GT(rest.triangle_count(), 3000u);
  float lo = 1e9f, hi = -1e9f;
  for (const auto& p : rest.positions_m) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  EXPECT_NEAR(hi - lo, 1.75f, 1e-3f);
  int torso = 0;
  for (const core::BodyPart p : rest.parts) torso += p == core::BodyPart::Torso;
  EXPECT_GT(torso, 200);
}

// Retargeting keeps the target's (the mesh's) bone lengths at every instant, while the bones'
// directions follow the clip.
TEST(HumanZaeBody, RetargetingKeepsTheMeshBoneLengthsAndTheClipDirections) {
  const Human h = make_human(zae_person());
  const Human clip_only = make_human(testing::cmu_person());
  const core::PersonPose rest_like = pose_at(h, 0.0);
  const auto len = [](const core::PersonPose& p, core::Joint a, core::Joint b) {
    return (p.p_world_m[core::index(a)] - p.p_world_m[core::index(b)]).norm();
  };
  const auto dir = [](const core::PersonPose& p, core::Joint a, core::Joint b) {
    return (p.p_world_m[core::index(b)] - p.p_world_m[core::index(a)]).normalized();
  };
  const std::vector<std::pair<core::Joint, core::Joint>> limbs = {{core::Joint::RShoulder, core::Joint::RElbow},
                                                                  {core::Joint::RElbow, core::Joint::RWrist},
                                                                  {core::Joint::LHip, core::Joint::LKnee},
                                                                  {core::Joint::LKnee, core::Joint::LAnkle},
                                                                  {core::Joint::Neck, core::Joint::Head}};
  for (double t = 0.0; t < 20.0; t += 0.7) {
    const core::PersonPose p = pose_at(h, t), c = pose_at(clip_only, t);
    for (const auto& [a, b] : limbs) {
      EXPECT_NEAR(len(p, a, b), len(rest_like, a, b), 1e-9) << t;
      EXPECT_GT(dir(p, a, b).dot(dir(c, a, b)), 0.9999) << t;
    }
  }
}

TEST(HumanZaeBody, SkinFollowsTheRetargetedBones) {
  const Human h = make_human(zae_person());
  TriangleMesh mesh;
  for (double t : {0.0, 5.0, 12.0}) {
    pose_mesh(h, t, mesh);
    const auto segs = bone_segments_at(h, t);
    double worst = 0;
    for (const auto& p : mesh.positions_m) {
      double best = 1e9;
      for (const auto& s : segs) {
        const Eigen::Vector3d ab = s.b_m - s.a_m, q = p.cast<double>();
        const double u = std::clamp((q - s.a_m).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (q - (s.a_m + u * ab)).norm());
      }
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 0.25) << t;
  }
}

// The landmark file is read as strictly as a rig map: a misspelt point is an error at its line.
TEST(HumanZaeBody, LandmarkFileErrorNamesTheFileLineAndPoint) {
  const std::filesystem::path dir = std::filesystem::path(MVSKEL_BINARY_DIR) / "bad_landmarks";
  std::filesystem::create_directories(dir);
  std::string text = core::io::read_file(testing::kRigsDir + "human_zae_landmarks.yaml").value_or("");
  ASSERT_NE(text.find("\n  r_toe:"), std::string::npos);
  text.replace(text.find("\n  r_toe:"), 9, "\n  r_tow:");
  std::ofstream(dir / "human_zae_landmarks.yaml") << text;
  // default_rigs_dir() reads $MVSKEL_RIGS_DIR; the previous value comes back however this ends.
  struct RigsDir {
    std::optional<std::string> old;
    explicit RigsDir(const std::string& d) {
      if (const char* v = std::getenv("MVSKEL_RIGS_DIR")) old = v;
      setenv("MVSKEL_RIGS_DIR", d.c_str(), 1);
    }
    ~RigsDir() { old ? setenv("MVSKEL_RIGS_DIR", old->c_str(), 1) : unsetenv("MVSKEL_RIGS_DIR"); }
  } rigs_dir(dir.string());
  std::string e = "(no error)";
  try {
    make_human(zae_person());
  } catch (const core::InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("human_zae_landmarks.yaml:28:3: unknown key 'r_tow' in points (did you mean 'r_toe'? valid keys: head,"),
            std::string::npos) << e;
}

}  // namespace
}  // namespace mvskel::sim::humans
