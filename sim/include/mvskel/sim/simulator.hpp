#pragma once
// The simulator's streaming API: a scene in, captures out, in capture-time order across cameras
// (the order a real network's frames arrive in), without touching the disk. Each capture is
// rendered at its own camera's capture times (depth at the depth stamp, colour at the colour
// stamp), passed through that camera's Kinect v2 sensor model and registration, and comes with
// its exact ground truth.
//
// Captures are independent given the people's poses, so worker threads (each with its own GL
// context, renderer and posed meshes) compute them ahead of the caller, capture i on worker
// i mod threads; next() hands them out in schedule order. Each capture is a pure function of the
// scene and its schedule entry, so the output is byte-identical whatever the thread count.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/capture.hpp"
#include "mvskel/sim/render/gl_context.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim {

struct SimulatorOptions {
  std::vector<std::string> cameras;    // render only these (by name); empty: all. Indices stay the scene's.
  std::optional<double> duration_s;    // override the scene's duration (shorter runs)
  int max_frames_per_camera = -1;      // stop each camera after this many captures (-1: no limit)
  // Worker threads rendering captures ahead of next(): 0 = one per core
  // (std::thread::hardware_concurrency), 1 = everything on the caller's thread, no worker.
  int threads = 0;
  render::GlApi gl = render::GlApi::Auto;             // the GL context each renderer draws with (gl_context.hpp)
};

class Simulator {
 public:
  // Loads every person's clip and body and creates the GL contexts (one per worker), then starts
  // the workers. Throws InputError for an unknown camera name, bad scene content (missing asset,
  // unmapped bone...) or threads < 0; std::runtime_error when no GL context can be created.
  explicit Simulator(const scene::Scene& scene, SimulatorOptions options = {});
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  // Total captures this run will deliver (for progress bars).
  std::size_t capture_count() const;
  std::size_t delivered() const;

  // The next capture in time order into `out` (its Mats are fresh per call); false at the end.
  // Rethrows what computing that capture threw (on a worker or not).
  bool next(SimulatedCapture& out);

  // Ground truth at any instant: every person's joints in the world frame.
  std::vector<core::PersonPose> poses_at(double t_s) const;

  const scene::Scene& scene() const;
  const core::CameraRig& true_rig() const;
  double duration_s() const;
  std::string renderer_description() const;
  int threads() const;  // workers computing captures (1: the caller's thread)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvskel::sim
