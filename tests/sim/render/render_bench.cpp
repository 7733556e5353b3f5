// Renderer throughput on this machine (llvmpipe): depth+labels frames per second (target >= 120,
// i.e. four Kinects at 30 Hz in real time, with one person) and QHD colour frames per second
// (target >= 30), with 1 and 5 people in the default 6 m room seen by four corner Kinects.
//
// The people are a benchmark load, not a model of the humans module: closed meshes of ~8k
// triangles made of capsules (head, torso, limbs) with body-part labels, re-posed every frame so
// that positions and normals are uploaded as the skinned meshes will be.
//
// "CPU" is the process's CPU time per frame, llvmpipe's worker threads included: on a machine
// shared with other jobs real time stretches, CPU time does not. LP_NUM_THREADS=0 makes llvmpipe
// render in the calling thread, so 1 / CPU time is then the frame rate of one free core.
#include <cmath>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "mvskel/sim/render/room_meshes.hpp"

namespace mvskel::sim::render {
namespace {

// A capsule from a to b of radius r: `segments` around, `cap_rings` per hemisphere, `body_rings`
// along the cylinder. Appended to mesh with outward normals and counter-clockwise windings.
void add_capsule(TriangleMesh& mesh, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r, core::BodyPart part,
                 Rgb8 colour, int segments, int cap_rings, int body_rings) {
  const Eigen::Vector3f axis = (b - a).normalized();
  const Eigen::Vector3f helper = std::abs(axis.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  const Eigen::Vector3f ex = axis.cross(helper).normalized(), ey = axis.cross(ex);
  struct Ring { Eigen::Vector3f centre; float radius; float normal_axial; float normal_radial; };
  std::vector<Ring> rings;
  const float pi = std::numbers::pi_v<float>;
  for (int k = 0; k <= cap_rings; ++k) {  // hemisphere at a, from the pole to the equator
    const float phi = -pi / 2 + pi / 2 * k / cap_rings;
    rings.push_back({a + axis * (r * std::sin(phi)), r * std::cos(phi), std::sin(phi), std::cos(phi)});
  }
  for (int k = 1; k < body_rings; ++k)
    rings.push_back({a + (b - a) * (static_cast<float>(k) / body_rings), r, 0.0f, 1.0f});
  for (int k = 0; k <= cap_rings; ++k) {  // hemisphere at b, from the equator to the pole
    const float phi = pi / 2 * k / cap_rings;
    rings.push_back({b + axis * (r * std::sin(phi)), r * std::cos(phi), std::sin(phi), std::cos(phi)});
  }
  const auto first = static_cast<std::uint32_t>(mesh.positions_m.size());
  for (const Ring& ring : rings)
    for (int j = 0; j <= segments; ++j) {
      const float theta = 2 * pi * j / segments;
      const Eigen::Vector3f radial = ex * std::cos(theta) + ey * std::sin(theta);
      mesh.positions_m.push_back(ring.centre + radial * ring.radius);
      mesh.normals.push_back((radial * ring.normal_radial + axis * ring.normal_axial).normalized());
      mesh.colours.push_back(colour);
      mesh.parts.push_back(part);
    }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t k = 0; k + 1 < rings.size(); ++k)
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
      const std::uint32_t p = first + k * stride + j, q = p + stride;
      for (std::array<std::uint32_t, 3> t : {std::array{p, q, q + 1}, std::array{p, q + 1, p + 1}}) {
        // Orient each triangle by its vertex normal (pole triangles are degenerate and harmless).
        const Eigen::Vector3f face = (mesh.positions_m[t[1]] - mesh.positions_m[t[0]])
                                         .cross(mesh.positions_m[t[2]] - mesh.positions_m[t[0]]);
        if (face.dot(mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]]) < 0) std::swap(t[1], t[2]);
        mesh.indices.insert(mesh.indices.end(), t.begin(), t.end());
      }
    }
}

// A standing figure at the origin facing +x, about 1.75 m tall, ~8k triangles.
TriangleMesh capsule_person() {
  TriangleMesh m;
  const Rgb8 skin{224, 172, 140}, shirt{40, 90, 170}, trousers{50, 50, 60};
  const int s = 24, cap = 6, body = 4;
  add_capsule(m, {0, 0, 1.58f}, {0, 0, 1.66f}, 0.1f, core::BodyPart::Head, skin, s, cap, body);
  add_capsule(m, {0, 0, 1.1f}, {0, 0, 1.42f}, 0.16f, core::BodyPart::Torso, shirt, s, cap, body);
  add_capsule(m, {0, 0, 0.92f}, {0, 0, 1.0f}, 0.15f, core::BodyPart::Pelvis, trousers, s, cap, body);
  for (float side : {-1.0f, 1.0f}) {
    const bool right = side < 0;
    add_capsule(m, {0, 0.22f * side, 1.4f}, {0.05f, 0.26f * side, 1.12f}, 0.045f,
                right ? core::BodyPart::RUpperArm : core::BodyPart::LUpperArm, shirt, s, cap, body);
    add_capsule(m, {0.05f, 0.26f * side, 1.1f}, {0.2f, 0.25f * side, 0.9f}, 0.04f,
                right ? core::BodyPart::RForearm : core::BodyPart::LForearm, skin, s, cap, body);
    add_capsule(m, {0, 0.1f * side, 0.85f}, {0.02f, 0.11f * side, 0.5f}, 0.07f,
                right ? core::BodyPart::RThigh : core::BodyPart::LThigh, trousers, s, cap, body);
    add_capsule(m, {0.02f, 0.11f * side, 0.46f}, {0.0f, 0.11f * side, 0.1f}, 0.05f,
                right ? core::BodyPart::RShin : core::BodyPart::LShin, trousers, s, cap, body);
  }
  return m;
}

struct BenchScene {
  std::vector<core::RigCamera> cameras;
  std::vector<TriangleMesh> room;
  TriangleMesh person_template;
  std::vector<TriangleMesh> people;
  std::vector<PersonMeshRef> refs;

  explicit BenchScene(int people_count) {
    scene::Room r;
    r.furniture.push_back({{-2.0, 2.0}, {1.2, 0.6, 0.75}, 0.0, {120, 100, 80}});
    room = build_room_meshes(r);
    const double corner = 2.8;
    for (int i = 0; i < 4; ++i) {
      const double sx = (i == 0 || i == 3) ? 1 : -1, sy = i < 2 ? 1 : -1;
      core::RigCamera cam;
      cam.name = "kinect_" + std::to_string(i);
      cam.calib = core::kinect_v2_preset(core::ColourResolution::QHD540p);
      cam.T_world_colour = core::look_at({sx * corner, sy * corner, 2.2}, {0, 0, 0.9});
      cameras.push_back(cam);
    }
    person_template = capsule_person();
    const Eigen::Vector2f places[] = {{0, 0}, {1.1f, 0.9f}, {-1.0f, 0.8f}, {0.8f, -1.2f}, {-1.2f, -1.0f}};
    people.assign(static_cast<std::size_t>(people_count), person_template);
    for (int i = 0; i < people_count; ++i) refs.push_back({i, &people[static_cast<std::size_t>(i)]});
    for (int i = 0; i < people_count; ++i) pose(i, places[i], 0.0f);
  }

  // Re-poses person i: a sway about its vertical axis, as a stand-in for the skinned pose.
  void pose(int i, const Eigen::Vector2f& xy, float t) {
    TriangleMesh& m = people[static_cast<std::size_t>(i)];
    const Eigen::Matrix3f R = Eigen::AngleAxisf(0.3f * std::sin(t + i), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    const Eigen::Vector3f offset(xy.x(), xy.y(), 0);
    for (std::size_t v = 0; v < m.positions_m.size(); ++v) {
      m.positions_m[v] = R * person_template.positions_m[v] + offset;
      m.normals[v] = R * person_template.normals[v];
    }
  }

  void animate(int frame) {
    const float t = frame / 30.0f;
    for (std::size_t i = 0; i < people.size(); ++i) {
      TriangleMesh& m = people[i];
      const Eigen::Vector3f centre = m.positions_m[0];
      pose(static_cast<int>(i), Eigen::Vector2f(centre.x(), centre.y()), t);
    }
  }
};

void BM_DepthAndLabels(benchmark::State& state) {
  BenchScene scene(static_cast<int>(state.range(0)));
  Renderer renderer;
  renderer.set_scene_meshes(scene.room);
  DepthView view;
  int frame = 0;
  for (auto _ : state) {
    scene.animate(frame);
    const core::RigCamera& cam = scene.cameras[static_cast<std::size_t>(frame % 4)];
    renderer.render_depth(cam.calib.depth, cam.T_world_depth(), scene.refs, view);
    benchmark::DoNotOptimize(view.depth_m.data);
    ++frame;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // Real-time factor of four Kinects at 30 Hz: 1 means depth+labels keep up exactly.
  state.counters["rt_4x30Hz"] =
      benchmark::Counter(static_cast<double>(state.iterations()) / 120.0, benchmark::Counter::kIsRate);
  state.counters["triangles_per_person"] = static_cast<double>(scene.person_template.triangle_count());
  state.SetLabel(renderer.context_description());
}

void BM_ColourQhd(benchmark::State& state) {
  BenchScene scene(static_cast<int>(state.range(0)));
  Renderer renderer;
  renderer.set_scene_meshes(scene.room);
  ColourView view;
  int frame = 0;
  for (auto _ : state) {
    scene.animate(frame);
    const core::RigCamera& cam = scene.cameras[static_cast<std::size_t>(frame % 4)];
    renderer.render_colour(cam.calib.colour, cam.T_world_colour, scene.refs, view);
    benchmark::DoNotOptimize(view.bgr.data);
    ++frame;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles_per_person"] = static_cast<double>(scene.person_template.triangle_count());
}

BENCHMARK(BM_DepthAndLabels)->ArgName("people")->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_ColourQhd)->ArgName("people")->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace mvskel::sim::render

BENCHMARK_MAIN();
