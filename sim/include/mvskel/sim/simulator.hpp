#pragma once
// The simulator's streaming API: a scene in, captures out, in capture-time order across cameras
// (the order a real network's frames arrive in), without touching the disk. Each capture is
// rendered at its own camera's capture times (depth at the depth stamp, colour at the colour
// stamp), passed through that camera's Kinect v2 sensor model and registration, and comes with
// its exact ground truth.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/capture.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim {

struct SimulatorOptions {
  std::vector<std::string> cameras;    // render only these (by name); empty: all. Indices stay the scene's.
  std::optional<double> duration_s;    // override the scene's duration (shorter runs)
  int max_frames_per_camera = -1;      // stop each camera after this many captures (-1: no limit)
};

class Simulator {
 public:
  // Loads every person's clip and body and creates the GL context. Throws InputError for an
  // unknown camera name or bad scene content (missing asset, unmapped bone...).
  explicit Simulator(const scene::Scene& scene, SimulatorOptions options = {});
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  // Total captures this run will deliver (for progress bars).
  std::size_t capture_count() const;
  std::size_t delivered() const;

  // The next capture in time order into `out` (its Mats are fresh per call); false at the end.
  bool next(SimulatedCapture& out);

  // Ground truth at any instant: every person's joints in the world frame.
  std::vector<core::PersonPose> poses_at(double t_s) const;

  const scene::Scene& scene() const;
  const core::CameraRig& true_rig() const;
  double duration_s() const;
  std::string renderer_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvskel::sim
