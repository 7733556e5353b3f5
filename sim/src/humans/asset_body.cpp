// Bodies from rigged assets (FBX / glTF / Collada with a skin): the asset's own mesh and weights,
// driven by the motion clip's bones of the same names.
#include <algorithm>
#include <map>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "humans/assimp_convert.hpp"
#include "humans/tube_mesh.hpp"

namespace mvskel::sim::humans {
namespace {

// The body part of a vertex: that of the paper joint whose bone carries most of its weight
// (nearest joint in the rest pose when no bone is mapped).
core::BodyPart part_near(const RestLandmarks& L, const Eigen::Vector3d& p) {
  static constexpr std::array<core::BodyPart, core::kNumJoints> kPart = {
      core::BodyPart::Head,   core::BodyPart::Neck,      core::BodyPart::RUpperArm, core::BodyPart::RForearm,
      core::BodyPart::RHand,  core::BodyPart::LUpperArm, core::BodyPart::LForearm,  core::BodyPart::LHand,
      core::BodyPart::RThigh, core::BodyPart::RShin,     core::BodyPart::RFoot,     core::BodyPart::LThigh,
      core::BodyPart::LShin,  core::BodyPart::LFoot,     core::BodyPart::Torso};
  int best = 0;
  for (int j = 1; j < core::kNumJoints; ++j)
    if ((L.joint[j] - p).squaredNorm() < (L.joint[best] - p).squaredNorm()) best = j;
  return kPart[best];
}

Rgb8 colour_of(core::BodyPart part, const Appearance& a) {
  switch (part) {
    case core::BodyPart::Head: case core::BodyPart::Neck: case core::BodyPart::RHand: case core::BodyPart::LHand:
    case core::BodyPart::RForearm: case core::BodyPart::LForearm: return a.skin;
    case core::BodyPart::Torso: case core::BodyPart::RUpperArm: case core::BodyPart::LUpperArm: return a.shirt;
    case core::BodyPart::RFoot: case core::BodyPart::LFoot: return a.shoes;
    default: return a.trousers;
  }
}

}  // namespace

SkinnedBody build_asset_body(const HumanModel& m) {
  const std::filesystem::path file = m.spec.body.asset.empty() ? m.spec.motion.clip : m.spec.body.asset;
  if (!std::filesystem::is_regular_file(file))
    throw core::InputError(m.spec.mark, "body asset '" + file.string() + "' does not exist");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                              aiProcess_LimitBoneWeights | aiProcess_GenSmoothNormals);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw core::InputError(m.spec.mark, "cannot read body asset '" + file.string() + "': " + importer.GetErrorString());
  const Skeleton asset_nodes = skeleton_from_nodes(scene->mRootNode);
  std::vector<Eigen::Affine3d> asset_global;
  compose_global(asset_nodes, asset_nodes.rest_local, asset_global);

  SkinnedBody body;
  std::map<int, int> skin_of_bone;
  const RestLandmarks L = rest_landmarks(m);
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* mesh = scene->mMeshes[mi];
    if (mesh->mNumBones == 0 || !mesh->HasFaces()) continue;
    const std::uint32_t base = static_cast<std::uint32_t>(body.rest.positions_m.size());
    std::vector<std::vector<std::pair<int, float>>> weights(mesh->mNumVertices);
    std::vector<Eigen::Affine3d> bone_bind;  // mesh space -> clip space at the bind pose
    for (unsigned bi = 0; bi < mesh->mNumBones; ++bi) {
      const aiBone* b = mesh->mBones[bi];
      const int bone = m.clip.skeleton.find(b->mName.C_Str());
      if (bone < 0)
        throw core::InputError(m.spec.mark, "bone '" + std::string(b->mName.C_Str()) + "' of body asset '" +
                                                file.string() + "' is not in motion clip '" + m.clip.file.string() +
                                                "'");
      if (!skin_of_bone.count(bone)) {
        skin_of_bone[bone] = static_cast<int>(body.skin_bones.size());
        body.skin_bones.push_back(bone);
        // Bind: the bone's rest transform in the body frame (the asset is bound in its rest pose).
        body.inverse_bind.push_back(m.rest_global_body[bone].inverse());
      }
      // Rest position of the vertex in clip space: the bone's rest global times its offset matrix.
      const int asset_bone = asset_nodes.find(b->mName.C_Str());
      bone_bind.push_back(asset_global[asset_bone < 0 ? 0 : asset_bone] * to_eigen(b->mOffsetMatrix));
      for (unsigned w = 0; w < b->mNumWeights; ++w)
        weights[b->mWeights[w].mVertexId].push_back({static_cast<int>(bi), b->mWeights[w].mWeight});
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      auto& ws = weights[v];
      std::sort(ws.begin(), ws.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      if (ws.size() > 4) ws.resize(4);
      float total = 0.0f;
      for (const auto& w : ws) total += w.second;
      const Eigen::Vector3d p_mesh(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z);
      Eigen::Vector3d p_clip = Eigen::Vector3d::Zero();
      SkinInfluence inf;
      if (total <= 0.0f) {
        inf.bone[0] = static_cast<std::uint16_t>(skin_of_bone.begin()->second);
        inf.weight[0] = 1.0f;
        p_clip = asset_global[0] * p_mesh;
      }
      for (std::size_t k = 0; k < ws.size() && total > 0.0f; ++k) {
        const aiBone* b = mesh->mBones[ws[k].first];
        inf.bone[k] = static_cast<std::uint16_t>(skin_of_bone.at(m.clip.skeleton.find(b->mName.C_Str())));
        inf.weight[k] = ws[k].second / total;
        p_clip += inf.weight[k] * (bone_bind[ws[k].first] * p_mesh);
      }
      const Eigen::Vector3d p_body = m.T_body_clip * p_clip;
      const core::BodyPart part = part_near(L, p_body);
      body.rest.positions_m.push_back(p_body.cast<float>());
      body.rest.normals.push_back(Eigen::Vector3f::UnitZ());
      body.rest.parts.push_back(part);
      body.rest.colours.push_back(colour_of(part, m.spec.appearance));
      body.influence.push_back(inf);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      if (mesh->mFaces[f].mNumIndices == 3)
        for (int k = 0; k < 3; ++k) body.rest.indices.push_back(base + mesh->mFaces[f].mIndices[k]);
  }
  if (body.rest.positions_m.empty())
    throw core::InputError(m.spec.mark, "body asset '" + file.string() + "' has no skinned mesh");
  finish_normals(body.rest);
  return body;
}

}  // namespace mvskel::sim::humans
