#include "mvskel/sim/simulator.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/capture_schedule.hpp"
#include "mvskel/sim/humans/human.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "mvskel/sim/render/renderer_process.hpp"
#include "mvskel/sim/render/room_meshes.hpp"
#include "mvskel/sim/sensor/camera_clock.hpp"
#include "mvskel/sim/sensor/registration.hpp"
#include "mvskel/sim/sensor/sensor_model.hpp"
#include "mvskel/sim/truth/frame_truth.hpp"
#include "thread_counts.hpp"

namespace mvskel::sim {

namespace {

// What every worker reads and nobody writes once the simulator is built.
struct SharedState {
  const scene::Scene* scene = nullptr;
  const core::CameraRig* rig = nullptr;
  const std::vector<humans::Human>* humans = nullptr;
  const std::vector<TriangleMesh>* room = nullptr;
  const std::vector<std::optional<sensor::SensorModel>>* sensors = nullptr;
  const std::vector<std::optional<sensor::Registration>>* registrations = nullptr;
};

// Whether renderers drawing with `api` would share one llvmpipe rasteriser per process.
bool draws_with_llvmpipe(render::GlApi api) {
  return api == render::GlApi::OsMesa || !render::egl_device_available();
}

// One renderer with its own GL context and posed meshes, in this process or in a renderer process
// of its own: computes any capture of the schedule. Used by one thread at a time (its context is
// current there).
class CaptureWorker {
 public:
  CaptureWorker(const SharedState& shared, render::GlApi gl, bool in_own_process)
      : shared_(shared), meshes_(shared.humans->size()) {
    if (in_own_process) {
      remote_.emplace(render::RendererOptions{}, gl);
      remote_->set_scene_meshes(*shared_.room);
    } else {
      local_.emplace(render::RendererOptions{}, render::create_gl_context(gl));
      local_->set_scene_meshes(*shared_.room);
    }
  }

  std::string description() const { return remote_ ? remote_->context_description() : local_->context_description(); }

  void compute(const sensor::Capture& cap, SimulatedCapture& out) {
    const scene::Scene& scene = *shared_.scene;
    const auto ci = static_cast<std::size_t>(cap.camera_index);
    const core::RigCamera& camera = shared_.rig->cameras[ci];

    // Depth at the depth stamp, colour at the colour stamp: Kinect v2 does not trigger them together.
    pose_people(cap.stamp_s);
    render::DepthView depth_view = remote_ ? remote_->render_depth(camera, refs_) : local_->render_depth(camera, refs_);
    pose_people(cap.colour_stamp_s);
    render::ColourView colour_view = remote_ ? remote_->render_colour(camera, refs_) : local_->render_colour(camera, refs_);
    if (remote_) {
      // A renderer process's views live in memory it overwrites next time: the labels that the
      // capture keeps (its truth's and its depth image's) become the capture's own.
      depth_view.instance = depth_view.instance.clone();
      depth_view.part = depth_view.part.clone();
      colour_view.instance = colour_view.instance.clone();
      colour_view.part = colour_view.part.clone();
    }

    out = SimulatedCapture{};
    out.frame = sensor::measure_frame(*(*shared_.sensors)[ci], *(*shared_.registrations)[ci], depth_view, colour_view, cap,
                              camera.name, scene.seed);

    // Truth of each image at its own stamp: joints, visibility and colour projections at the colour
    // stamp, depth-image projections at the depth stamp.
    const std::vector<core::PersonPose> colour_poses = humans::poses_at(*shared_.humans, cap.colour_stamp_s);
    const std::vector<core::PersonPose> depth_poses =
        cap.stamp_s == cap.colour_stamp_s ? colour_poses : humans::poses_at(*shared_.humans, cap.stamp_s);
    out.truth = truth::make_frame_truth(camera, cap.camera_index, cap.frame_index,
                                 truth::CapturePoses{cap.colour_stamp_s, colour_poses, depth_poses}, colour_view);
    out.depth_instance = depth_view.instance;
    out.depth_part = depth_view.part;
  }

 private:
  // Poses every person's mesh at t (skipped when already there: colour and depth usually share it).
  void pose_people(double t_s) {
    if (t_s == posed_at_s_) return;
    const std::vector<humans::Human>& humans = *shared_.humans;
    refs_.clear();
    for (std::size_t i = 0; i < humans.size(); ++i) {
      humans::pose_mesh(humans[i], t_s, meshes_[i]);
      refs_.push_back({humans[i].person_id, &meshes_[i]});
    }
    posed_at_s_ = t_s;
  }

  SharedState shared_;
  std::optional<render::Renderer> local_;            // exactly one of the two
  std::optional<render::RendererProcess> remote_;
  std::vector<TriangleMesh> meshes_;  // one per person, reused every frame
  std::vector<render::PersonMeshRef> refs_;
  double posed_at_s_ = -1.0;
};

}  // namespace

struct Simulator::Impl {
  scene::Scene scene;
  SimulatorOptions options;
  core::CameraRig rig;
  double duration_s = 0;
  std::vector<humans::Human> humans;
  std::vector<TriangleMesh> room;
  std::vector<std::optional<sensor::SensorModel>> sensors;       // per scene camera (empty if not rendered)
  std::vector<std::optional<sensor::Registration>> registrations;
  std::vector<sensor::Capture> schedule;
  std::size_t cursor = 0;
  std::string description;
  bool renderer_processes = false;  // each worker's renderer in a process of its own

  // threads == 1: the caller's worker. Otherwise one thread per worker; worker w computes
  // schedule entries w, w + n, w + 2n, ... into its queue, at most detail::kCapturesAheadPerWorker ahead.
  std::unique_ptr<CaptureWorker> inline_worker;
  struct Slot {
    std::size_t index = 0;
    SimulatedCapture capture;
    std::exception_ptr error;
  };
  struct Lane {
    std::deque<Slot> ready;
    std::thread thread;
  };
  std::vector<Lane> lanes;
  std::mutex mutex;
  std::condition_variable changed;
  bool stopping = false;

  explicit Impl(const scene::Scene& s, SimulatorOptions o) : scene(s), options(std::move(o)), rig(s.true_rig()) {
    duration_s = options.duration_s.value_or(scene.duration_s);
    if (!(duration_s > 0)) throw core::InputError("simulator: duration must be > 0 s");
    if (options.threads < 0) throw core::InputError("simulator: threads = " + std::to_string(options.threads) + ": must be >= 0");

    const std::vector<bool> wanted = cameras_used(scene, options.cameras);

    for (const humans::PersonSpec& p : scene.people) humans.push_back(humans::make_human(p));
    room = render::build_room_meshes(scene.room);

    sensors.resize(scene.cameras.size());
    registrations.resize(scene.cameras.size());
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
      if (!wanted[i]) continue;
      const scene::SceneCamera& cam = scene.cameras[i];
      sensors[i].emplace(cam.sensor, cam.calib.depth);
      registrations[i].emplace(cam.calib);
    }
    schedule = capture_schedule(scene, wanted, duration_s, options.max_frames_per_camera);

    const SharedState shared{&scene, &rig, &humans, &room, &sensors, &registrations};
    const int n = std::clamp(detail::resolve_thread_count(options.threads), 1,
                             static_cast<int>(std::max<std::size_t>(schedule.size(), 1)));
    renderer_processes = options.renderer_processes == RendererProcesses::Always ||
                         (options.renderer_processes == RendererProcesses::Auto && n >= 2 && draws_with_llvmpipe(options.gl));
    // Auto is best effort: without the worker program (a copied `mvskel` far from its build
    // tree) the renderers stay here, and the description says why.
    std::string unavailable;
    if (renderer_processes && options.renderer_processes == RendererProcesses::Auto) {
      try {
        render::render_worker_path();
      } catch (const std::exception& e) {
        renderer_processes = false;
        unavailable = std::string(" (no renderer processes: ") + e.what() + ")";
      }
    }
    if (n == 1) {
      inline_worker = std::make_unique<CaptureWorker>(shared, options.gl, renderer_processes);
      description = inline_worker->description();
    } else {
      start_workers(shared, n);
    }
    description += unavailable;
  }

  ~Impl() { stop_workers(); }

  // Each thread builds its worker itself (a GL context is made current on the thread that
  // uses it) and reports its description, or why it failed, before computing anything.
  void start_workers(const SharedState& shared, int n) {
    lanes.resize(static_cast<std::size_t>(n));
    std::vector<std::string> descriptions(static_cast<std::size_t>(n));
    std::exception_ptr start_error;
    int started = 0;
    for (int w = 0; w < n; ++w) {
      lanes[static_cast<std::size_t>(w)].thread = std::thread([this, shared, n, w, &descriptions, &start_error, &started] {
        std::unique_ptr<CaptureWorker> worker;
        {
          std::exception_ptr error;
          try {
            worker = std::make_unique<CaptureWorker>(shared, options.gl, renderer_processes);
          } catch (...) {
            error = std::current_exception();
          }
          std::lock_guard lock(mutex);
          if (worker) descriptions[static_cast<std::size_t>(w)] = worker->description();
          if (error && !start_error) start_error = error;
          ++started;
          changed.notify_all();
          if (!worker) return;
        }
        run_lane(*worker, static_cast<std::size_t>(w), static_cast<std::size_t>(n));
      });
    }
    std::unique_lock lock(mutex);
    changed.wait(lock, [&] { return started == n; });
    if (start_error) {
      lock.unlock();
      stop_workers();
      std::rethrow_exception(start_error);
    }
    description = descriptions[0];
  }

  void run_lane(CaptureWorker& worker, std::size_t w, std::size_t n) {
    Lane& lane = lanes[w];
    for (std::size_t i = w; i < schedule.size(); i += n) {
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return stopping || lane.ready.size() < detail::kCapturesAheadPerWorker; });
        if (stopping) return;
      }
      Slot slot;
      slot.index = i;
      try {
        worker.compute(schedule[i], slot.capture);
      } catch (...) {
        slot.error = std::current_exception();
      }
      std::lock_guard lock(mutex);
      const bool failed = slot.error != nullptr;
      lane.ready.push_back(std::move(slot));
      changed.notify_all();
      if (failed) return;  // next() rethrows it; nothing after it is delivered
    }
  }

  void stop_workers() {
    {
      std::lock_guard lock(mutex);
      stopping = true;
    }
    changed.notify_all();
    for (Lane& lane : lanes)
      if (lane.thread.joinable()) lane.thread.join();
  }

  void take(std::size_t index, SimulatedCapture& out) {
    if (inline_worker) {
      inline_worker->compute(schedule[index], out);
      return;
    }
    Lane& lane = lanes[index % lanes.size()];
    Slot slot;
    {
      std::unique_lock lock(mutex);
      changed.wait(lock, [&] { return !lane.ready.empty(); });
      slot = std::move(lane.ready.front());
      lane.ready.pop_front();
    }
    changed.notify_all();
    if (slot.index != index) throw std::logic_error("Simulator: a worker delivered captures out of order");
    if (slot.error) std::rethrow_exception(slot.error);
    out = std::move(slot.capture);
  }
};

Simulator::Simulator(const scene::Scene& scene, SimulatorOptions options)
    : impl_(std::make_unique<Impl>(scene, std::move(options))) {}
Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

std::size_t Simulator::capture_count() const { return impl_->schedule.size(); }
std::size_t Simulator::delivered() const { return impl_->cursor; }
const scene::Scene& Simulator::scene() const { return impl_->scene; }
const core::CameraRig& Simulator::true_rig() const { return impl_->rig; }
double Simulator::duration_s() const { return impl_->duration_s; }
std::string Simulator::renderer_description() const { return impl_->description; }
int Simulator::threads() const { return impl_->inline_worker ? 1 : static_cast<int>(impl_->lanes.size()); }
int Simulator::renderer_processes() const { return impl_->renderer_processes ? threads() : 0; }

RendererProcesses parse_renderer_processes(const std::string& name, const std::string& what) {
  for (RendererProcesses mode : {RendererProcesses::Auto, RendererProcesses::Never, RendererProcesses::Always})
    if (name == renderer_processes_name(mode)) return mode;
  throw core::InputError(what + " = '" + name + "': must be one of auto, never, always");
}

const char* renderer_processes_name(RendererProcesses mode) {
  switch (mode) {
    case RendererProcesses::Auto: return "auto";
    case RendererProcesses::Never: return "never";
    case RendererProcesses::Always: return "always";
  }
  return "?";
}

std::vector<core::PersonPose> Simulator::poses_at(double t_s) const { return humans::poses_at(impl_->humans, t_s); }

bool Simulator::next(SimulatedCapture& out) {
  Impl& s = *impl_;
  if (s.cursor >= s.schedule.size()) return false;
  try {
    s.take(s.cursor++, out);
  } catch (...) {
    s.cursor = s.schedule.size();  // a failed capture ends the run: nothing after it is delivered
    throw;
  }
  return true;
}

}  // namespace mvskel::sim
