// Skinning cost per person per frame (target: below 0.2 ms for an 8k-vertex person on one core).
// BM_PoseMesh: the whole pose_mesh of the default mannequin (clip sampling + bones + skinning).
// BM_Skin8k: skinning alone of an 8192-vertex body: the mannequin's vertices and influences
// repeated to 8192 (same 1-2 influences per vertex), so the figure is per 8k vertices.
#include <benchmark/benchmark.h>

#include "humans/human_model.hpp"

namespace {

mvskel::sim::humans::Human cmu_human() {
  mvskel::sim::humans::PersonSpec spec;
  spec.motion.clip = "/usr/share/assimp/models/BVH/01_01.bvh";
  return mvskel::sim::humans::make_human(spec);
}

void BM_PoseMesh(benchmark::State& state) {
  const auto h = cmu_human();
  mvskel::sim::TriangleMesh mesh;
  double t = 0;
  for (auto _ : state) {
    mvskel::sim::humans::pose_mesh(h, t, mesh);
    benchmark::DoNotOptimize(mesh.positions_m.data());
    t += 1.0 / 30.0;
  }
  state.counters["vertices"] = static_cast<double>(mesh.positions_m.size());
  state.counters["triangles"] = static_cast<double>(mesh.triangle_count());
}
BENCHMARK(BM_PoseMesh)->Unit(benchmark::kMicrosecond);

void BM_Skin8k(benchmark::State& state) {
  const auto h = cmu_human();
  const mvskel::sim::humans::SkinnedBody& src = h.model->body;
  mvskel::sim::humans::SkinnedBody body;
  body.skin_bones = src.skin_bones;
  body.inverse_bind = src.inverse_bind;
  const std::size_t n = src.rest.positions_m.size();
  for (std::size_t v = 0; v < 8192; ++v) {
    body.rest.positions_m.push_back(src.rest.positions_m[v % n]);
    body.rest.normals.push_back(src.rest.normals[v % n]);
    body.rest.colours.push_back(src.rest.colours[v % n]);
    body.rest.parts.push_back(src.rest.parts[v % n]);
    body.influence.push_back(src.influence[v % n]);
  }
  body.rest.indices = src.rest.indices;
  mvskel::sim::humans::BonePose pose;
  mvskel::sim::humans::pose_bones(*h.model, 2.0, pose);
  mvskel::sim::TriangleMesh mesh;
  for (auto _ : state) {
    mvskel::sim::humans::skin_body(body, pose, mesh);
    benchmark::DoNotOptimize(mesh.positions_m.data());
  }
  state.counters["vertices"] = 8192;
}
BENCHMARK(BM_Skin8k)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
