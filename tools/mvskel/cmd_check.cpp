// `mvskel check scene.yaml`: loads a scene with every check the loader makes, runs what a render
// runs before its first capture (the tracker: and detector: sections; the simulator's set-up:
// each person's clip, rig map and body, each camera's sensor, registration and clock), and prints
// what it holds (cameras, people, duration), how much of the floor the cameras cover, and the
// memory a render of it is expected to need (sim/memory_estimate.hpp), with a warning on stderr
// when that exceeds the machine's. A bad scene is one error line `file:LINE:COL: message` and
// exit code 2 (main.cpp prints InputError).
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mvskel/sim/humans/human.hpp"
#include "mvskel/sim/memory_estimate.hpp"
#include "mvskel/sim/simulator.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"
#include "subcommand.hpp"
// The coverage computation is private to mvskel_sim (sim/src/scene/); tools/CMakeLists.txt does
// not put sim/src on the include path, so it is reached relative to this file.
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/scene/coverage.hpp"

namespace mvskel::cli {
namespace {

using sim::humans::BodyKind;
using sim::scene::Scene;

struct ClipLength {
  int frames = 0;
  double frame_time_s = 0.0;
};

// A BVH file states its length in its header ("Frames:", "Frame Time:"): cheap to read without
// loading the clip. Other formats need assimp, and the humans module reports them.
std::optional<ClipLength> bvh_length(const std::filesystem::path& clip) {
  if (clip.extension() != ".bvh" && clip.extension() != ".BVH") return std::nullopt;
  std::ifstream in(clip);
  std::string line;
  ClipLength len;
  for (int n = 0; n < 100000 && std::getline(in, line); ++n) {
    if (line.rfind("Frames:", 0) == 0) len.frames = std::atoi(line.c_str() + 7);
    if (line.rfind("Frame Time:", 0) == 0) {
      len.frame_time_s = std::atof(line.c_str() + 11);
      break;
    }
  }
  if (len.frames <= 0 || len.frame_time_s <= 0) return std::nullopt;
  return len;
}

std::string body_name(BodyKind k) {
  switch (k) {
    case BodyKind::Mannequin: return "mannequin";
    case BodyKind::Human: return "human";
    case BodyKind::Asset: return "asset";
  }
  return "?";
}

// Where a person's path (the hip centre, sampled at 10 Hz over the scene) is outside the floor:
// the first such instant, its position, and for how long. A clip's root motion is not aware of
// the room, so a placement that walks it through a wall is only seen here (or in the images).
struct RoomExit {
  double first_t_s = 0.0;
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  double outside_s = 0.0;
};

std::optional<RoomExit> room_exit(const Scene& s, const sim::humans::Human& human) {
  constexpr double kStep_s = 0.1;
  const Eigen::Vector2d half = 0.5 * s.room.size_m;
  std::optional<RoomExit> exit;
  const int steps = static_cast<int>(std::floor(s.duration_s / kStep_s + 1e-9));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kStep_s;
    const core::PersonPose pose = sim::humans::pose_at(human, t);
    const Eigen::Vector2d xy = 0.5 * (pose.p_world_m[core::index(core::Joint::RHip)] +
                                      pose.p_world_m[core::index(core::Joint::LHip)]).head<2>();
    if (std::abs(xy.x()) <= half.x() && std::abs(xy.y()) <= half.y()) continue;
    if (!exit) exit = RoomExit{t, xy, 0.0};
    exit->outside_s += kStep_s;
  }
  return exit;
}

void print_summary(const Scene& s, const std::vector<std::string>& warnings, std::ostream& out) {
  out << fmt::format("scene {}: {:g} s, seed {}\n", s.path.string(), s.duration_s, s.seed);
  out << fmt::format("room {:g} x {:g} m, {}, {} furniture box{}\n", s.room.size_m.x(), s.room.size_m.y(),
                     s.room.walls ? fmt::format("walls {:g} m high", s.room.wall_height_m) : std::string("no walls"),
                     s.room.furniture.size(), s.room.furniture.size() == 1 ? "" : "es");

  out << fmt::format("cameras ({}):\n", s.cameras.size());
  out << fmt::format("  {:<8} {:<24} {:>6} {:>6}  {:<9} {:<9} {:>7}  {}\n", "name", "position (m)", "yaw", "pitch",
                     "colour", "depth", "rate", "sensor");
  for (const auto& c : s.cameras) {
    const Eigen::Vector3d p = c.T_world_colour.translation();
    const Eigen::Vector3d axis = c.T_world_colour.linear().col(2);  // optical axis (camera z) in the world
    const double yaw_deg = std::atan2(axis.y(), axis.x()) * 180.0 / std::numbers::pi;
    const double pitch_deg = std::asin(std::clamp(axis.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
    out << fmt::format("  {:<8} {:<24} {:6.1f} {:6.1f}  {:<9} {:<9} {:>4g} Hz  {}\n", c.name,
                       fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z()), yaw_deg, pitch_deg,
                       fmt::format("{}x{}", c.calib.colour.width_px, c.calib.colour.height_px),
                       fmt::format("{}x{}", c.calib.depth.width_px, c.calib.depth.height_px), c.clock.rate_hz,
                       c.sensor.preset);
  }

  out << fmt::format("people ({}):\n", s.people.size());
  for (const auto& p : s.people) {
    std::string clip = p.motion.clip.string();
    if (auto len = bvh_length(p.motion.clip))
      clip += fmt::format(" ({:.1f} s, {} frames at {:.0f} Hz)", len->frames * len->frame_time_s, len->frames,
                          1.0 / len->frame_time_s);
    out << fmt::format("  {:<8} {} {:.2f} m, clip {}, offset {:g} s, speed {:g}, {}{}\n", p.name, body_name(p.body.kind),
                       p.body.height_m, clip, p.motion.time_offset_s, p.motion.speed,
                       p.motion.loop ? "looped" : "clamped",
                       p.placement.path.empty() ? "" : fmt::format(", path of {} waypoints", p.placement.path.size()));
  }

  const double cell_m = 0.1;
  const auto rows = sim::scene::floor_coverage(s, {0.0, 1.3}, cell_m);
  out << fmt::format("coverage of the floor ({:g} cm grid; point in a depth image and its depth range, occlusion "
                     "ignored):\n",
                     cell_m * 100);
  out << fmt::format("  {:<22} {:>8} {:>8} {:>8}\n", "height", ">=1 cam", ">=2", ">=3");
  for (const auto& r : rows)
    out << fmt::format("  {:<22} {:>7.1f}% {:>7.1f}% {:>7.1f}%\n",
                       fmt::format("{:.2f} m{}", r.height_m, r.height_m > 0 ? " (chest)" : " (floor)"),
                       100 * r.share(1), 100 * r.share(2), 100 * r.share(3));
  for (const auto& w : warnings) out << w << "\n";

  // `mvskel render` with its default threads (one simulator worker and one writer per core).
  const mvskel::sim::MemoryEstimate memory = mvskel::sim::estimate_memory(s, 0, 0);
  const std::uint64_t machine = mvskel::sim::physical_memory_bytes();
  const auto gib = [](std::uint64_t b) { return static_cast<double>(b) / (1ull << 30); };
  out << fmt::format("memory of a render: {:.2f} GiB expected ({} renderer(s) of {:.2f} GiB, {} captures of {:.2f} GiB "
                     "in flight); this machine has {:.1f} GiB\n",
                     gib(memory.total_bytes()), memory.workers, gib(memory.renderer_bytes), memory.captures_in_flight,
                     gib(memory.capture_bytes), gib(machine));
  if (machine > 0 && memory.total_bytes() > machine)
    std::cerr << fmt::format("warning: {}: a render of this scene is expected to need {:.1f} GiB, more than this "
                             "machine's {:.1f} GiB; render fewer threads (--threads 1) or smaller cameras\n",
                             s.path.string(), gib(memory.total_bytes()), gib(machine));
  out << "OK\n";
}

const cli::Registration reg{{"check", "Validate a scene file and print a summary (cameras, people, coverage)",
  [](CLI::App& app) -> std::function<int()> {
    auto file = std::make_shared<std::string>();
    app.add_option("scene", *file, "scene file (YAML, docs/scene-format.md)")->required();
    return [file] {
      const Scene scene = sim::scene::load_scene(*file);
      // The sections the loader keeps as YAML for the tracker's parsers.
      pipeline::fusion_settings(scene);
      pipeline::detector_settings(scene);
      // The simulator's set-up, the one `render` and `bench` run before their first capture: every
      // person's clip, rig map and body, the room's meshes, each camera's sensor model,
      // registration and clock schedule. So a scene check passes, render does not refuse. One
      // thread: no worker starts rendering captures ahead, which a check does not need.
      sim::SimulatorOptions set_up_only;
      set_up_only.threads = 1;
      const sim::Simulator simulator(scene, set_up_only);
      std::vector<std::string> warnings;
      for (const auto& person : scene.people) {
        const sim::humans::Human human = sim::humans::make_human(person);
        if (!scene.room.walls) continue;
        if (const auto e = room_exit(scene, human))
          warnings.push_back(fmt::format(
              "warning: {} leaves the room at t = {:.1f} s (hips at x {:.2f}, y {:.2f} m; the floor is +-{:g} x +-{:g} m) "
              "and is outside for {:.1f} s of {:g} s: move its placement or shorten the scene",
              person.name, e->first_t_s, e->xy_m.x(), e->xy_m.y(), 0.5 * scene.room.size_m.x(),
              0.5 * scene.room.size_m.y(), e->outside_s, scene.duration_s));
      }
      print_summary(scene, warnings, std::cout);
      return 0;
    };
  }}};

}  // namespace
}  // namespace mvskel::cli
