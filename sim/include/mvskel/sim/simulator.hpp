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
// scene and its schedule entry, so the output is byte-identical whatever the thread count, and
// wherever the renderers run (SimulatorOptions::renderer_processes).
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

// Whether each worker's renderer runs in a process of its own (render/renderer_process.hpp).
// Mesa's llvmpipe rasterises the GL contexts of one process one at a time, so 2+ workers drawing
// with it gain little in one process (docs/renderer.md "Threads").
//   Auto    a renderer process per worker when there are 2+ workers and the GL context is
//           llvmpipe's (OSMesa, or EGL without a GPU); in this process otherwise, and when the
//           worker program cannot be found (renderer_description() then says so)
//   Never   every renderer in this process
//   Always  a renderer process per worker, also for one worker
enum class RendererProcesses { Auto, Never, Always };

// "auto", "never", "always" -> RendererProcesses; InputError naming `what` otherwise.
RendererProcesses parse_renderer_processes(const std::string& name, const std::string& what);
const char* renderer_processes_name(RendererProcesses mode);

struct SimulatorOptions {
  std::vector<std::string> cameras;    // render only these (by name); empty: all. Indices stay the scene's.
  std::optional<double> duration_s;    // override the scene's duration (shorter runs)
  int max_frames_per_camera = -1;      // stop each camera after this many captures (-1: no limit)
  // Worker threads rendering captures ahead of next(): 0 = one per core
  // (std::thread::hardware_concurrency), 1 = everything on the caller's thread, no worker.
  int threads = 0;
  render::GlApi gl = render::GlApi::Auto;             // the GL context each renderer draws with (gl_context.hpp)
  RendererProcesses renderer_processes = RendererProcesses::Auto;
};

class Simulator {
 public:
  // Loads every person's clip and body and creates the GL contexts (one per worker, in renderer
  // processes as options.renderer_processes says), then starts the workers. Throws InputError for
  // an unknown camera name, bad scene content (missing asset, unmapped bone...) or threads < 0;
  // std::runtime_error when no GL context can be created or a renderer process cannot start.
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
  int renderer_processes() const;  // renderer processes the workers draw in (0: all in this process)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvskel::sim
