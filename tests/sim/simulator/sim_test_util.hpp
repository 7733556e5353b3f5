#pragma once
// Helpers for the simulator's integration tests: small scenes written in the test (parsed against
// scenes/, so rigs/cmu_bvh.yaml and assimp: clips resolve), a run collecting every capture, and
// byte-wise image comparison.
#include <cstring>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"
#include "sim/image_bytes.hpp"

namespace mvskel::sim::simulator::test {

inline std::filesystem::path scenes_dir() { return std::filesystem::path(MVSKEL_SOURCE_DIR) / "scenes"; }

// ci_tiny's room and person; `cameras` is the YAML of the cameras sequence entries and
// `defaults` an optional camera_defaults body (both indented as list items / mapping fields).
struct TinyScene {
  std::uint64_t seed = 1;
  double duration_s = 2.0;
  std::string defaults;  // e.g. "  sensor: ideal\n"
  std::string cameras =
      "  - name: C0\n"
      "    pose: {position: [-2.3, -2.3, 2.4], look_at: [0, 0, 1]}\n"
      "  - name: C2\n"
      "    pose: {position: [2.3, 2.3, 2.4], look_at: [0, 0, 1]}\n"
      "    clock: {offset_s: 0.017}\n";
  std::string people =
      "  - name: P0\n"
      "    motion: {clip: \"assimp:BVH/01_03.bvh\", rig_map: rigs/cmu_bvh.yaml}\n"
      "    placement: {xy_m: [0.8, -0.8]}\n";

  std::string yaml() const {
    std::string text = "duration_s: " + std::to_string(duration_s) + "\nseed: " + std::to_string(seed) +
                       "\nroom:\n  size_m: [5, 5]\n  wall_height_m: 2.8\n";
    if (!defaults.empty()) text += "camera_defaults:\n" + defaults;
    text += "cameras:\n" + cameras;
    if (!people.empty()) text += "people:\n" + people;
    return text;
  }
  scene::Scene parse() const { return scene::parse_scene(yaml(), "test_scene.yaml", scenes_dir()); }
};

inline std::vector<SimulatedCapture> run_all(const scene::Scene& scene, const SimulatorOptions& options = {}) {
  Simulator simulator(scene, options);
  std::vector<SimulatedCapture> captures;
  SimulatedCapture c;
  while (simulator.next(c)) captures.push_back(c);
  return captures;
}

using sim::test::same_bytes;

inline int differing_pixels(const cv::Mat& a, const cv::Mat& b) {
  int n = 0;
  const std::size_t px = a.elemSize();
  for (int r = 0; r < a.rows; ++r)
    for (int c = 0; c < a.cols; ++c)
      if (std::memcmp(a.ptr(r) + c * px, b.ptr(r) + c * px, px) != 0) ++n;
  return n;
}

}  // namespace mvskel::sim::simulator::test
