// CPU linear-blend skinning: v' = sum_i w_i M_i v with M_i = T_world_clip * G_i(t) * bind_i^-1.
// Float 3x4 matrices blended per vertex; normals by the blended linear part, renormalised where
// bones blend (each bone's matrix is a rigid motion, so the inverse transpose is not needed).
#include "humans/human_model.hpp"

namespace mvskel::sim::humans {

void skin_body(const SkinnedBody& body, const BonePose& pose, TriangleMesh& out) {
  thread_local std::vector<SkinMatrix> skin;
  skin.resize(body.skin_bones.size());
  for (std::size_t b = 0; b < body.skin_bones.size(); ++b)
    skin[b] = (pose.T_world_clip * pose.global[body.skin_bones[b]] * body.inverse_bind[b]).matrix().topRows<3>().cast<float>();
  skin_with(body, skin.data(), out);
}

void skin_with(const SkinnedBody& body, const SkinMatrix* bone_m, TriangleMesh& out) {
  using Mat34 = SkinMatrix;
  const std::size_t n = body.rest.positions_m.size();
  // Same sizes after the first call: these assignments copy without reallocating. Colours, parts
  // and indices are copied every time so one mesh may be reused for several people.
  out.positions_m.resize(n);
  out.normals.resize(n);
  out.colours = body.rest.colours;
  out.parts = body.rest.parts;
  out.indices = body.rest.indices;
  const Eigen::Vector3f* p_in = body.rest.positions_m.data();
  const Eigen::Vector3f* n_in = body.rest.normals.data();
  Eigen::Vector3f* p_out = out.positions_m.data();
  Eigen::Vector3f* n_out = out.normals.data();
  for (std::size_t v = 0; v < n; ++v) {
    const SkinInfluence& inf = body.influence[v];
    const Eigen::Vector3f& p = p_in[v];
    const Eigen::Vector3f& q = n_in[v];
    if (inf.weight[1] <= 0.0f) {
      // One bone (most vertices): a rigid motion, so the normal stays unit length.
      const Mat34& m = bone_m[inf.bone[0]];
      p_out[v] = m.leftCols<3>() * p + m.col(3);
      n_out[v] = m.leftCols<3>() * q;
      continue;
    }
    Mat34 m = inf.weight[0] * bone_m[inf.bone[0]];
    for (int k = 1; k < 4; ++k)
      if (inf.weight[k] > 0.0f) m += inf.weight[k] * bone_m[inf.bone[k]];
    p_out[v] = m.leftCols<3>() * p + m.col(3);
    const Eigen::Vector3f nv = m.leftCols<3>() * q;
    const float len2 = nv.squaredNorm();
    n_out[v] = len2 > 0.0f ? Eigen::Vector3f(nv / std::sqrt(len2)) : q;
  }
}

}  // namespace mvskel::sim::humans
