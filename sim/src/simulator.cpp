#include "mvskel/sim/simulator.hpp"

#include <algorithm>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/humans/human.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "mvskel/sim/render/room_meshes.hpp"
#include "mvskel/sim/sensor/camera_clock.hpp"
#include "mvskel/sim/sensor/registration.hpp"
#include "mvskel/sim/sensor/sensor_model.hpp"
#include "mvskel/sim/truth/frame_truth.hpp"

namespace mvskel::sim {

struct Simulator::Impl {
  scene::Scene scene;
  SimulatorOptions options;
  core::CameraRig rig;
  double duration_s = 0;
  std::vector<humans::Human> humans;
  std::vector<TriangleMesh> meshes;      // one per person, reused every frame
  std::vector<render::PersonMeshRef> refs;
  render::Renderer renderer;
  std::vector<std::optional<sensor::SensorModel>> sensors;       // per scene camera (empty if not rendered)
  std::vector<std::optional<sensor::Registration>> registrations;
  std::vector<sensor::Capture> schedule;
  std::size_t cursor = 0;
  double posed_at_s = -1.0;

  explicit Impl(const scene::Scene& s, SimulatorOptions o) : scene(s), options(std::move(o)), rig(s.true_rig()) {
    duration_s = options.duration_s.value_or(scene.duration_s);
    if (!(duration_s > 0)) throw core::InputError("simulator: duration must be > 0 s");

    std::vector<bool> wanted(scene.cameras.size(), options.cameras.empty());
    for (const std::string& name : options.cameras) {
      const auto i = rig.find(name);
      if (!i) {
        std::string names;
        for (const auto& c : scene.cameras) names += (names.empty() ? "" : ", ") + c.name;
        throw core::InputError("unknown camera '" + name + "' (the scene has: " + names + ")");
      }
      wanted[static_cast<std::size_t>(*i)] = true;
    }

    for (const humans::PersonSpec& p : scene.people) humans.push_back(humans::make_human(p));
    meshes.resize(humans.size());
    renderer.set_scene_meshes(render::build_room_meshes(scene.room));

    std::vector<std::vector<sensor::Capture>> per_camera;
    sensors.resize(scene.cameras.size());
    registrations.resize(scene.cameras.size());
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
      if (!wanted[i]) continue;
      const scene::SceneCamera& cam = scene.cameras[i];
      sensors[i].emplace(cam.sensor, cam.calib.depth);
      registrations[i].emplace(cam.calib);
      std::vector<sensor::Capture> captures =
          sensor::CameraClock(cam.clock, scene.seed, static_cast<int>(i)).schedule(duration_s);
      if (options.max_frames_per_camera >= 0 && captures.size() > static_cast<std::size_t>(options.max_frames_per_camera))
        captures.resize(static_cast<std::size_t>(options.max_frames_per_camera));
      per_camera.push_back(std::move(captures));
    }
    schedule = sensor::merge_schedules(per_camera);
  }

  // Poses every person's mesh at t (skipped when already there: colour and depth usually share it).
  void pose_people(double t_s) {
    if (t_s == posed_at_s) return;
    refs.clear();
    for (std::size_t i = 0; i < humans.size(); ++i) {
      humans::pose_mesh(humans[i], t_s, meshes[i]);
      refs.push_back({humans[i].person_id, &meshes[i]});
    }
    posed_at_s = t_s;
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
std::string Simulator::renderer_description() const { return impl_->renderer.context_description(); }

std::vector<core::PersonPose> Simulator::poses_at(double t_s) const {
  std::vector<core::PersonPose> poses;
  poses.reserve(impl_->humans.size());
  for (const humans::Human& h : impl_->humans) poses.push_back(humans::pose_at(h, t_s));
  return poses;
}

bool Simulator::next(SimulatedCapture& out) {
  Impl& s = *impl_;
  if (s.cursor >= s.schedule.size()) return false;
  const sensor::Capture cap = s.schedule[s.cursor++];
  const auto ci = static_cast<std::size_t>(cap.camera_index);
  const core::RigCamera& camera = s.rig.cameras[ci];

  // Depth at the depth stamp, colour at the colour stamp: Kinect v2 does not trigger them together.
  s.pose_people(cap.stamp_s);
  const render::DepthView depth_view = s.renderer.render_depth(camera, s.refs);
  s.pose_people(cap.colour_stamp_s);
  const render::ColourView colour_view = s.renderer.render_colour(camera, s.refs);

  out = SimulatedCapture{};
  out.frame = sensor::measure_frame(*s.sensors[ci], *s.registrations[ci], depth_view, colour_view, cap, camera.name,
                            s.scene.seed);

  // Truth of each image at its own stamp: joints, visibility and colour projections at the colour
  // stamp, depth-image projections at the depth stamp.
  const std::vector<core::PersonPose> colour_poses = poses_at(cap.colour_stamp_s);
  const std::vector<core::PersonPose> depth_poses =
      cap.stamp_s == cap.colour_stamp_s ? colour_poses : poses_at(cap.stamp_s);
  out.truth = truth::make_frame_truth(camera, cap.camera_index, cap.frame_index,
                               truth::CapturePoses{cap.colour_stamp_s, colour_poses, depth_poses}, colour_view);
  out.depth_instance = depth_view.instance;
  out.depth_part = depth_view.part;
  return true;
}

}  // namespace mvskel::sim
