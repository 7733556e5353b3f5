// Motion clips read with assimp, sampled by time with slerp between keys.
#include <algorithm>
#include <cmath>
#include <functional>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "humans/assimp_convert.hpp"
#include "mvskel/sim/humans/motion.hpp"

namespace mvskel::sim::humans {

int Skeleton::find(std::string_view name) const {
  for (int i = 0; i < size(); ++i)
    if (names[i] == name) return i;
  return -1;
}

void compose_global(const Skeleton& s, const std::vector<Eigen::Affine3d>& local,
                    std::vector<Eigen::Affine3d>& global) {
  global.resize(local.size());
  for (int i = 0; i < s.size(); ++i)
    global[i] = s.parent[i] < 0 ? local[i] : global[s.parent[i]] * local[i];
}

Skeleton skeleton_from_nodes(const aiNode* root) {
  Skeleton s;
  std::function<void(const aiNode*, int)> visit = [&](const aiNode* n, int parent) {
    const int me = s.size();
    s.names.emplace_back(n->mName.C_Str());
    s.parent.push_back(parent);
    s.rest_local.push_back(to_eigen(n->mTransformation));
    for (unsigned c = 0; c < n->mNumChildren; ++c) visit(n->mChildren[c], me);
  };
  visit(root, -1);
  return s;
}

MotionClip load_motion_clip(const std::filesystem::path& file, const core::SourceMark& where) {
  if (!std::filesystem::is_regular_file(file))
    throw core::InputError(where, "motion clip '" + file.string() + "' does not exist");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw core::InputError(where, "cannot read motion clip '" + file.string() + "': " + importer.GetErrorString());
  if (scene->mNumAnimations == 0)
    throw core::InputError(where, "motion clip '" + file.string() + "' has no animation");

  MotionClip clip;
  clip.file = file;
  clip.skeleton = skeleton_from_nodes(scene->mRootNode);
  const aiAnimation* anim = scene->mAnimations[0];
  clip.name = anim->mName.C_Str();
  // assimp leaves mTicksPerSecond at 0 when the file does not say; its own default is 25.
  const double tps = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 25.0;
  clip.key_rate_hz = tps;
  double last = 0.0;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    const int bone = clip.skeleton.find(ch->mNodeName.C_Str());
    if (bone < 0)
      throw core::InputError(where, "motion clip '" + file.string() + "': animated bone '" +
                                  ch->mNodeName.C_Str() + "' is not in its node hierarchy");
    BoneTrack t;
    t.bone = bone;
    for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) {
      t.position_t_s.push_back(ch->mPositionKeys[k].mTime / tps);
      const aiVector3D& v = ch->mPositionKeys[k].mValue;
      t.position.emplace_back(v.x, v.y, v.z);
    }
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
      t.rotation_t_s.push_back(ch->mRotationKeys[k].mTime / tps);
      const aiQuaternion& q = ch->mRotationKeys[k].mValue;
      t.rotation.push_back(Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized());
    }
    for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) {
      t.scale_t_s.push_back(ch->mScalingKeys[k].mTime / tps);
      const aiVector3D& v = ch->mScalingKeys[k].mValue;
      t.scale.emplace_back(v.x, v.y, v.z);
    }
    for (const auto* times : {&t.position_t_s, &t.rotation_t_s, &t.scale_t_s})
      if (!times->empty()) last = std::max(last, times->back());
    clip.tracks.push_back(std::move(t));
  }
  clip.duration_s = std::max(last, anim->mDuration / tps);
  return clip;
}

namespace {

// Keys at t >= cut moved to t - cut; when none is, the last key alone at 0 (a constant channel).
template <class Value>
void drop_keys_before(std::vector<double>& times, std::vector<Value>& values, double cut) {
  if (times.empty()) return;
  // Keys sit on multiples of the frame time; the tolerance absorbs the file's rounding of it.
  const double eps = 1e-6;
  std::size_t first = 0;
  while (first < times.size() && times[first] < cut - eps) ++first;
  if (first == times.size()) first = times.size() - 1;
  times.erase(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(first));
  values.erase(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(first));
  for (double& t : times) t = std::max(0.0, t - cut);
}

}  // namespace

void drop_leading_frames(MotionClip& clip, int frames, const core::SourceMark& where) {
  if (frames <= 0) return;
  const double cut = frames / clip.key_rate_hz;
  if (!(clip.duration_s > cut))
    throw core::InputError(where, "motion clip '" + clip.file.string() + "' has no frames after its " +
                                std::to_string(frames) + " reference frame(s) (rig map reference_frames)");
  for (BoneTrack& t : clip.tracks) {
    drop_keys_before(t.position_t_s, t.position, cut);
    drop_keys_before(t.rotation_t_s, t.rotation, cut);
    drop_keys_before(t.scale_t_s, t.scale, cut);
  }
  clip.duration_s -= cut;
}

double clip_time_s(const MotionSpec& spec, double duration_s, double t_scene_s) {
  const double t = spec.time_offset_s + spec.speed * t_scene_s;
  if (duration_s <= 0.0) return 0.0;
  if (spec.loop) {
    double w = std::fmod(t, duration_s);
    if (w < 0.0) w += duration_s;
    return w;
  }
  return std::clamp(t, 0.0, duration_s);
}

Eigen::Quaterniond slerp_shortest(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double u) {
  // Eigen's slerp already takes the shorter arc; normalise against drift from the keys.
  return a.slerp(u, b).normalized();
}

namespace {

// Index k and weight u with t between times[k] and times[k+1] (u in [0, 1]).
std::pair<std::size_t, double> bracket(const std::vector<double>& times, double t) {
  if (times.size() < 2 || t <= times.front()) return {0, 0.0};
  if (t >= times.back()) return {times.size() - 1, 0.0};
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - times.begin()) - 1;
  const double span = times[k + 1] - times[k];
  return {k, span > 0.0 ? (t - times[k]) / span : 0.0};
}

Eigen::Vector3d lerp_keys(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& v, double t) {
  const auto [k, u] = bracket(times, t);
  if (u == 0.0) return v[k];
  return (1.0 - u) * v[k] + u * v[k + 1];
}

}  // namespace

void sample_local(const MotionClip& clip, double t, std::vector<Eigen::Affine3d>& local) {
  local = clip.skeleton.rest_local;
  for (const BoneTrack& tr : clip.tracks) {
    const Eigen::Affine3d& rest = clip.skeleton.rest_local[tr.bone];
    // The rest transform is decomposed only for a kind of key the track lacks (SVD is not free).
    Eigen::Matrix3d rest_rotation = Eigen::Matrix3d::Identity(), rest_scaling = Eigen::Matrix3d::Identity();
    if (tr.rotation.empty() || tr.scale.empty()) rest.computeRotationScaling(&rest_rotation, &rest_scaling);
    const Eigen::Vector3d p = tr.position.empty() ? Eigen::Vector3d(rest.translation())
                                                  : lerp_keys(tr.position_t_s, tr.position, t);
    Eigen::Quaterniond q(rest_rotation);
    if (!tr.rotation.empty()) {
      const auto [k, u] = bracket(tr.rotation_t_s, t);
      q = u == 0.0 ? tr.rotation[k] : slerp_shortest(tr.rotation[k], tr.rotation[k + 1], u);
    }
    const Eigen::Vector3d s = tr.scale.empty() ? Eigen::Vector3d(rest_scaling.diagonal())
                                               : lerp_keys(tr.scale_t_s, tr.scale, t);
    Eigen::Affine3d a = Eigen::Affine3d::Identity();
    a.translate(p).rotate(q).scale(s);  // assimp's convention: T * R * S
    local[tr.bone] = a;
  }
}

}  // namespace mvskel::sim::humans
