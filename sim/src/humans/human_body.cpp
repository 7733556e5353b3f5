// The realistic body: Collada/human.zae (an A-pose mesh without bones) rigged automatically to
// any clip. Its rest skeleton comes from a landmark file (scenes/rigs/human_zae_landmarks.yaml);
// each of its 15 segment bones takes, at every instant, the orientation of the matching part of
// the clip's skeleton (a frame from the segment's direction and a second direction: hips,
// shoulders, ears, or the clip bone's rotated forward axis for limbs, which carries the twist),
// so joint directions follow the clip while bone lengths stay the mesh's. Skin weights fall off
// smoothly with the vertex's distance to each bone relative to that bone's thickness.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <meshoptimizer.h>

#include "humans/clip_axes.hpp"
#include "humans/tube_mesh.hpp"
#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::sim::humans {
namespace {

// Target points: the 15 joints, then these.
enum Extra {
  kHipCentre = core::kNumJoints,
  kHeadTop,
  kRHandTip,
  kLHandTip,
  kRToe,
  kLToe,
  kFace0,
  kNumPoints = kFace0 + kNumFacePoints
};
enum class Secondary { Points, BoneForward, BoneUp };

struct TargetBone {
  core::BodyPart part;
  int origin;                 // target point the bone turns about
  int end;                    // target point along its primary direction
  std::vector<int> carries;   // target points that move with it
  core::Joint src_bone_joint;       // clip bone (via this joint's mapping) for BoneForward / BoneUp / hand & foot
  Secondary secondary;
  int sec_a = 0, sec_b = 0;   // for Points: the direction sec_b - sec_a (target and source points)
  double radius_m;            // thickness at 1.75 m, for the weights
};

const std::vector<TargetBone>& target_bones() {
  using J = core::Joint;
  static const std::vector<TargetBone> k = {
      {core::BodyPart::Pelvis,
       kHipCentre,
       core::index(J::Chest),
       {core::index(J::Chest), core::index(J::RHip), core::index(J::LHip)},
       J::Chest,
       Secondary::Points,
       core::index(J::RHip),
       core::index(J::LHip),
       0.15},
      {core::BodyPart::Torso,
       core::index(J::Chest),
       core::index(J::Neck),
       {core::index(J::Neck), core::index(J::RShoulder), core::index(J::LShoulder)},
       J::Chest,
       Secondary::Points,
       core::index(J::RShoulder),
       core::index(J::LShoulder),
       0.15},
      {core::BodyPart::Head,
       core::index(J::Neck),
       core::index(J::Head),
       {core::index(J::Head), kHeadTop, kFace0, kFace0 + 1, kFace0 + 2, kFace0 + 3, kFace0 + 4},
       J::Head,
       Secondary::Points,
       kFace0 + 4,
       kFace0 + 3,
       0.09},
      {core::BodyPart::RUpperArm,
       core::index(J::RShoulder),
       core::index(J::RElbow),
       {core::index(J::RElbow)},
       J::RShoulder,
       Secondary::BoneForward,
       0,
       0,
       0.05},
      {core::BodyPart::RForearm,
       core::index(J::RElbow),
       core::index(J::RWrist),
       {core::index(J::RWrist)},
       J::RElbow,
       Secondary::BoneForward,
       0,
       0,
       0.04},
      {core::BodyPart::RHand,
       core::index(J::RWrist),
       kRHandTip,
       {kRHandTip},
       J::RWrist,
       Secondary::BoneForward,
       0,
       0,
       0.035},
      {core::BodyPart::LUpperArm,
       core::index(J::LShoulder),
       core::index(J::LElbow),
       {core::index(J::LElbow)},
       J::LShoulder,
       Secondary::BoneForward,
       0,
       0,
       0.05},
      {core::BodyPart::LForearm,
       core::index(J::LElbow),
       core::index(J::LWrist),
       {core::index(J::LWrist)},
       J::LElbow,
       Secondary::BoneForward,
       0,
       0,
       0.04},
      {core::BodyPart::LHand,
       core::index(J::LWrist),
       kLHandTip,
       {kLHandTip},
       J::LWrist,
       Secondary::BoneForward,
       0,
       0,
       0.035},
      {core::BodyPart::RThigh,
       core::index(J::RHip),
       core::index(J::RKnee),
       {core::index(J::RKnee)},
       J::RHip,
       Secondary::BoneForward,
       0,
       0,
       0.08},
      {core::BodyPart::RShin,
       core::index(J::RKnee),
       core::index(J::RAnkle),
       {core::index(J::RAnkle)},
       J::RKnee,
       Secondary::BoneForward,
       0,
       0,
       0.055},
      {core::BodyPart::RFoot, core::index(J::RAnkle), kRToe, {kRToe}, J::RAnkle, Secondary::BoneUp, 0, 0, 0.04},
      {core::BodyPart::LThigh,
       core::index(J::LHip),
       core::index(J::LKnee),
       {core::index(J::LKnee)},
       J::LHip,
       Secondary::BoneForward,
       0,
       0,
       0.08},
      {core::BodyPart::LShin,
       core::index(J::LKnee),
       core::index(J::LAnkle),
       {core::index(J::LAnkle)},
       J::LKnee,
       Secondary::BoneForward,
       0,
       0,
       0.055},
      {core::BodyPart::LFoot, core::index(J::LAnkle), kLToe, {kLToe}, J::LAnkle, Secondary::BoneUp, 0, 0, 0.04}};
  return k;
}

// Hand and foot directions are not given by two clip joints: they come from the clip bone's
// rotation applied to its rest direction.
bool primary_from_bone(int bone_index) {
  const core::BodyPart p = target_bones()[bone_index].part;
  return p == core::BodyPart::RHand || p == core::BodyPart::LHand || p == core::BodyPart::RFoot ||
         p == core::BodyPart::LFoot;
}

Eigen::Matrix3d frame(const Eigen::Vector3d& primary, const Eigen::Vector3d& secondary) {
  Eigen::Matrix3d f;
  const Eigen::Vector3d e1 = primary.normalized();
  Eigen::Vector3d e2 = secondary - secondary.dot(e1) * e1;
  e2 = e2.norm() > 1e-9 ? Eigen::Vector3d(e2.normalized()) : e1.unitOrthogonal();
  f << e1, e2, e1.cross(e2);
  return f;
}

}  // namespace

struct Retarget {
  std::array<Eigen::Vector3d, kNumPoints> rest{};      // target points, body frame
  std::vector<Eigen::Matrix3d> rest_frame;             // per target bone
  std::vector<Eigen::Matrix3d> src_rest_rotation;      // clip bone rotation at rest, body frame
  std::vector<Eigen::Vector3d> src_rest_primary;       // for hands and feet
  double dz_m = 0.0;                                   // target hip height minus the clip's
  Eigen::Affine3d T_clip_body = Eigen::Affine3d::Identity();
  double body_scale = 1.0;                             // metres per clip unit in the body frame
};

namespace {

Eigen::Matrix3d bone_rotation(const HumanModel& m, const Eigen::Affine3d& global_clip) {
  const Eigen::Matrix3d r = m.T_body_clip.linear() * global_clip.linear();
  return r / r.col(0).norm();  // BVH / FBX bones are rotations with a uniform scale
}

// Source points at one instant (body frame): the 15 joints, hip centre, face.
std::array<Eigen::Vector3d, kNumPoints> source_points(const HumanModel& m, const std::vector<Eigen::Affine3d>& global) {
  std::array<Eigen::Vector3d, kNumPoints> p{};
  for (int j = 0; j < core::kNumJoints; ++j) p[j] = m.T_body_clip * (global[m.joint_bone[j]] * m.joint_local[j]);
  p[kHipCentre] = 0.5 * (p[core::index(core::Joint::RHip)] + p[core::index(core::Joint::LHip)]);
  for (int i = 0; i < kNumFacePoints; ++i) p[kFace0 + i] = m.T_body_clip * (global[m.face_bone] * m.face_local[i]);
  return p;
}

// Rotation of each target bone (body frame) at this instant, and the posed target points.
void solve(const HumanModel& m, const Retarget& r, const std::vector<Eigen::Affine3d>& global,
           std::vector<Eigen::Matrix3d>& R, std::array<Eigen::Vector3d, kNumPoints>& q) {
  const auto src = source_points(m, global);
  const auto& bones = target_bones();
  R.resize(bones.size());
  q = r.rest;
  q[kHipCentre] = src[kHipCentre] + Eigen::Vector3d(0, 0, r.dz_m);
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const TargetBone& tb = bones[b];
    const Eigen::Matrix3d rel =
        bone_rotation(m, global[m.joint_bone[core::index(tb.src_bone_joint)]]) * r.src_rest_rotation[b].transpose();
    const Eigen::Vector3d primary = primary_from_bone(static_cast<int>(b)) ? Eigen::Vector3d(rel * r.src_rest_primary[b])
                                                                           : Eigen::Vector3d(src[tb.end] - src[tb.origin]);
    Eigen::Vector3d secondary;
    switch (tb.secondary) {
      case Secondary::Points: secondary = src[tb.sec_b] - src[tb.sec_a]; break;
      case Secondary::BoneForward: secondary = rel * Eigen::Vector3d::UnitX(); break;
      case Secondary::BoneUp: secondary = rel * Eigen::Vector3d::UnitZ(); break;
    }
    R[b] = frame(primary, secondary) * r.rest_frame[b].transpose();
    // Bones are listed parents first, so q[origin] is already posed.
    for (int c : tb.carries) q[c] = q[tb.origin] + R[b] * (r.rest[c] - r.rest[tb.origin]);
  }
}

struct Landmarks {
  std::array<Eigen::Vector3d, kNumPoints> p{};
  Eigen::Matrix3d to_body = Eigen::Matrix3d::Identity();  // mesh axes -> body axes, with units
};

Landmarks load_landmarks(const std::filesystem::path& file) {
  static const std::array<const char*, kNumPoints> kNames = {
      "head", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow", "l_wrist", "r_hip", "r_knee",
      "r_ankle", "l_hip", "l_knee", "l_ankle", "chest", "", "head_top", "r_hand_tip", "l_hand_tip", "r_toe", "l_toe",
      "nose", "left_eye", "right_eye", "left_ear", "right_ear"};
  // Strict like a rig map (core's YAML reader): a misspelt or missing point is an error at its line.
  const std::string label = file.string();
  const core::yaml::Value doc(core::yaml::load_document(file), label, "", core::SourceMark{label, 1, 1});
  core::yaml::MapReader r = doc.as_map({"units_m", "up", "forward", "points"});
  const ClipAxes axes = read_clip_axes(r);
  const double units = r.number_or("units_m", 1.0, core::yaml::Range::positive());
  Landmarks L;
  L.to_body.row(0) = axes.forward.transpose();
  L.to_body.row(1) = axes.up.cross(axes.forward).transpose();
  L.to_body.row(2) = axes.up.transpose();
  L.to_body *= units;
  std::vector<std::string> names;
  for (const char* n : kNames)
    if (*n != '\0') names.emplace_back(n);
  core::yaml::MapReader pts = r.get("points").as_map(names);
  for (int i = 0; i < kNumPoints; ++i)
    if (i != kHipCentre) L.p[i] = L.to_body * pts.get(kNames[i]).as_vector<3>();
  L.p[kHipCentre] = 0.5 * (L.p[core::index(core::Joint::RHip)] + L.p[core::index(core::Joint::LHip)]);
  return L;
}

}  // namespace

SkinnedBody build_human_zae_body(HumanModel& m) {
  // Default: the assimp-testmodels copy ($MVSKEL_ASSIMP_MODELS_DIR overrides the Debian folder).
  const char* models = std::getenv("MVSKEL_ASSIMP_MODELS_DIR");
  const std::filesystem::path models_dir = models != nullptr && *models != '\0' ? models : "/usr/share/assimp/models";
  const std::filesystem::path file = m.spec.body.asset.empty() ? models_dir / "Collada" / "human.zae" : m.spec.body.asset;
  if (!std::filesystem::is_regular_file(file))
    throw core::InputError(m.spec.mark, "body mesh '" + file.string() + "' does not exist");
  Landmarks L = load_landmarks(default_rigs_dir() / "human_zae_landmarks.yaml");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (scene == nullptr || scene->mNumMeshes == 0)
    throw core::InputError(m.spec.mark, "cannot read body mesh '" + file.string() + "': " + importer.GetErrorString());

  // Gather all meshes (body and eyes) in the body frame, scaled to height_m, soles at z = 0.
  std::vector<float> xyz;
  std::vector<unsigned> idx;
  std::vector<bool> is_eye;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* mesh = scene->mMeshes[mi];
    const unsigned base = static_cast<unsigned>(xyz.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const Eigen::Vector3d p = L.to_body * Eigen::Vector3d(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z);
      xyz.insert(xyz.end(), {float(p.x()), float(p.y()), float(p.z())});
      is_eye.push_back(mi > 0);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      if (mesh->mFaces[f].mNumIndices == 3)
        for (int k = 0; k < 3; ++k) idx.push_back(base + mesh->mFaces[f].mIndices[k]);
  }
  float zmin = 1e30f, zmax = -1e30f;
  for (std::size_t i = 2; i < xyz.size(); i += 3) zmin = std::min(zmin, xyz[i]), zmax = std::max(zmax, xyz[i]);
  const double scale = m.spec.body.height_m / (zmax - zmin);
  for (std::size_t i = 0; i < xyz.size(); ++i) xyz[i] = float((xyz[i] - (i % 3 == 2 ? zmin : 0.0f)) * scale);
  for (auto& p : L.p) p = scale * (p - Eigen::Vector3d(0, 0, zmin));

  // Simplify to the triangle budget (meshoptimizer), then drop unused vertices.
  const std::size_t target = std::size_t(std::max(300, m.spec.body.max_triangles)) * 3;
  if (idx.size() > target) {
    std::vector<unsigned> out(idx.size());
    out.resize(meshopt_simplify(out.data(), idx.data(), idx.size(), xyz.data(), xyz.size() / 3, 12, target, 0.02f, 0, nullptr));
    if (out.size() > target)  // the error bound stopped it: allow the topology to change
      out.resize(meshopt_simplifySloppy(out.data(), idx.data(), idx.size(), xyz.data(), xyz.size() / 3, 12, target, 1.0f, nullptr));
    idx = std::move(out);
  }
  std::vector<unsigned> remap(xyz.size() / 3);
  const std::size_t nv = meshopt_optimizeVertexFetchRemap(remap.data(), idx.data(), idx.size(), remap.size());
  meshopt_remapIndexBuffer(idx.data(), idx.data(), idx.size(), remap.data());

  auto r = std::make_shared<Retarget>();
  r->rest = L.p;
  const auto& bones = target_bones();
  const RestLandmarks src_rest = rest_landmarks(m);
  std::vector<Eigen::Affine3d> rest_clip;
  compose_global(m.clip.skeleton, m.clip.skeleton.rest_local, rest_clip);
  const auto src = source_points(m, rest_clip);
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const TargetBone& tb = bones[b];
    const int clip_bone = m.joint_bone[core::index(tb.src_bone_joint)];
    r->src_rest_rotation.push_back(bone_rotation(m, rest_clip[clip_bone]));
    Eigen::Vector3d src_primary = src[tb.end] - src[tb.origin];
    if (tb.part == core::BodyPart::RHand)
      src_primary = src[core::index(core::Joint::RWrist)] - src[core::index(core::Joint::RElbow)];
    if (tb.part == core::BodyPart::LHand)
      src_primary = src[core::index(core::Joint::LWrist)] - src[core::index(core::Joint::LElbow)];
    if (tb.part == core::BodyPart::RFoot) src_primary = src_rest.r_toe - src[core::index(core::Joint::RAnkle)];
    if (tb.part == core::BodyPart::LFoot) src_primary = src_rest.l_toe - src[core::index(core::Joint::LAnkle)];
    r->src_rest_primary.push_back(src_primary);
    Eigen::Vector3d secondary = tb.secondary == Secondary::Points ? Eigen::Vector3d(r->rest[tb.sec_b] - r->rest[tb.sec_a])
                              : tb.secondary == Secondary::BoneForward ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    r->rest_frame.push_back(frame(r->rest[tb.end] - r->rest[tb.origin], secondary));
  }
  // Hip height: the target's legs (plus ankle height) against the clip's, so the feet stay on the floor.
  const auto leg = [](const auto& p, core::Joint h, core::Joint k, core::Joint a) {
    return (p[core::index(h)] - p[core::index(k)]).norm() + (p[core::index(k)] - p[core::index(a)]).norm();
  };
  const double tgt_leg =
      0.5 * (leg(r->rest, core::Joint::RHip, core::Joint::RKnee, core::Joint::RAnkle) +
             leg(r->rest, core::Joint::LHip, core::Joint::LKnee, core::Joint::LAnkle)) +
      0.5 * (r->rest[core::index(core::Joint::RAnkle)].z() + r->rest[core::index(core::Joint::LAnkle)].z());
  const double src_leg = 0.5 * (leg(src, core::Joint::RHip, core::Joint::RKnee, core::Joint::RAnkle) +
                                leg(src, core::Joint::LHip, core::Joint::LKnee, core::Joint::LAnkle)) +
                         (src[core::index(core::Joint::RAnkle)].z() - src_rest.r_heel.z());
  r->dz_m = tgt_leg - src_leg;
  r->T_clip_body = m.T_body_clip.inverse();

  // Skin weights: w_b = exp(-((d_b / r_b - min) / 0.15)^2) over the four nearest bones, d_b the
  // distance to bone b's rest segment and r_b its thickness: joints blend over a few centimetres,
  // neighbouring limbs (thighs, arm against torso) barely bleed.
  SkinnedBody body;
  const double size = m.spec.body.height_m / 1.75;
  for (std::size_t b = 0; b < bones.size(); ++b) {
    body.skin_bones.push_back(static_cast<int>(b));
    Eigen::Affine3d bind = Eigen::Affine3d::Identity();
    bind.translation() = r->rest[bones[b].origin];
    body.inverse_bind.push_back(bind.inverse());
  }
  body.rest.positions_m.resize(nv);
  std::vector<bool> eye(nv);
  for (std::size_t v = 0; v < remap.size(); ++v)
    if (remap[v] != ~0u) {
      body.rest.positions_m[remap[v]] = Eigen::Vector3f(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
      eye[remap[v]] = is_eye[v];
    }
  body.rest.indices = idx;
  const Appearance& look = m.spec.appearance;
  const Eigen::Vector3d nose = r->rest[core::index(core::Joint::Head)];
  for (std::size_t v = 0; v < nv; ++v) {
    const Eigen::Vector3d p = body.rest.positions_m[v].cast<double>();
    std::vector<std::pair<double, int>> d;
    for (std::size_t b = 0; b < bones.size(); ++b) {
      const Eigen::Vector3d a = r->rest[bones[b].origin],
                            e = r->rest[bones[b].end == core::index(core::Joint::Head) ? kHeadTop : bones[b].end];
      const Eigen::Vector3d ab = e - a;
      const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d.push_back({(p - (a + u * ab)).norm() / (bones[b].radius_m * size), static_cast<int>(b)});
    }
    std::sort(d.begin(), d.end());
    SkinInfluence inf;
    float total = 0;
    for (int k = 0; k < 4; ++k) {
      const float w = float(std::exp(-std::pow((d[k].first - d[0].first) / 0.15, 2)));
      if (w < 1e-3f) break;
      inf.bone[k] = static_cast<std::uint16_t>(d[k].second);
      inf.weight[k] = w;
      total += w;
    }
    for (float& w : inf.weight) w /= total;
    body.influence.push_back(inf);
    core::BodyPart part = bones[d[0].second].part;
    Rgb8 colour = look.skin;
    switch (part) {
      case core::BodyPart::Pelvis:
      case core::BodyPart::RThigh:
      case core::BodyPart::LThigh:
      case core::BodyPart::RShin:
      case core::BodyPart::LShin: colour = look.trousers; break;
      case core::BodyPart::Torso: colour = look.shirt; break;
      case core::BodyPart::RUpperArm: case core::BodyPart::LUpperArm: colour = look.shirt; break;
      case core::BodyPart::RFoot: case core::BodyPart::LFoot: colour = look.shoes; break;
      case core::BodyPart::Head:
        if (p.z() < nose.z() - 0.07 * size) part = core::BodyPart::Neck;
        else if (p.z() > nose.z() + 0.06 * size || (p.x() < nose.x() - 0.11 * size && p.z() > nose.z() - 0.04 * size)) colour = look.hair;
        break;
      default: break;
    }
    if (eye[v]) colour = {45, 30, 20};
    body.rest.parts.push_back(part);
    body.rest.colours.push_back(colour);
  }
  finish_normals(body.rest);
  m.retarget = std::move(r);
  return body;
}

void retarget_pose(const HumanModel& m, const BonePose& pose, RetargetPose& out) {
  const Retarget& r = *m.retarget;
  thread_local std::vector<Eigen::Matrix3d> R;
  std::array<Eigen::Vector3d, kNumPoints> q;
  solve(m, r, pose.global, R, q);
  const Eigen::Affine3d T_world_body = pose.T_world_clip * r.T_clip_body;
  const auto& bones = target_bones();
  out.skin.resize(bones.size());
  out.segments.resize(bones.size());
  for (std::size_t b = 0; b < bones.size(); ++b) {
    Eigen::Affine3d M = Eigen::Affine3d::Identity();
    M.linear() = R[b];
    M.translation() = q[bones[b].origin] - R[b] * r.rest[bones[b].origin];
    out.skin[b] = (T_world_body * M).matrix().topRows<3>().cast<float>();
    out.segments[b] = {T_world_body * q[bones[b].origin], T_world_body * q[bones[b].end]};
  }
  for (int j = 0; j < core::kNumJoints; ++j) out.joint_world[j] = T_world_body * q[j];
  for (int i = 0; i < kNumFacePoints; ++i) out.face_world[i] = T_world_body * q[kFace0 + i];
}

}  // namespace mvskel::sim::humans
