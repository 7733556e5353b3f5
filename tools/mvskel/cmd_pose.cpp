// `mvskel pose scene.yaml --at 3.5`: the ground-truth joints of every person at a scene time, and
// optionally a preview image of the posed bodies with the joints overlaid.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/sim/humans/human.hpp"
#include "mvskel/sim/humans/preview.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

Eigen::Vector3d parse_xyz(const std::string& text, const std::string& option) {
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',' || !in.eof())
    throw core::InputError(option + " must be x,y,z in metres (got '" + text + "')");
  // A preview camera in or near the room (a scene's room is at most tens of metres).
  if (!(v.norm() <= 1000.0)) throw core::InputError(option + " must be within 1000 m of the origin (got '" + text + "')");
  return v;
}

struct Options {
  std::string scene;
  double at_s = 0.0;
  std::string image;
  std::string camera_at = "4,-3,1.7";
  std::string look_at = "0,0,1";
  bool coco = false;
};

const cli::Registration reg{{"pose", "Print the ground-truth joints of every person at a scene time",
  [](CLI::App& app) -> std::function<int()> {
    auto o = std::make_shared<Options>();
    app.add_option("scene", o->scene, "scene file (YAML)")->required();
    app.add_option("--at", o->at_s, "scene time in seconds (0 to 3600)")
        ->required()
        ->check(cli::non_negative_at_most(sim::scene::kMaxSceneDuration_s, "a scene's duration_s limit"));
    app.add_flag("--coco", o->coco, "also print the COCO-17 keypoints");
    app.add_option("--image", o->image, "write a preview PNG of the posed people with their joints");
    app.add_option("--camera-at", o->camera_at, "preview camera position x,y,z (m)");
    app.add_option("--look-at", o->look_at, "preview camera target x,y,z (m)");
    return [o] {
      const sim::scene::Scene scene = sim::scene::load_scene(o->scene);
      std::vector<sim::humans::Human> people;
      for (const auto& spec : scene.people) people.push_back(sim::humans::make_human(spec));
      std::printf("# scene %s at t = %.4f s; world frame, metres\n", o->scene.c_str(), o->at_s);
      for (const auto& h : people) {
        const auto info = sim::humans::describe(h);
        std::printf("person %d %s (clip %.2f s at %.0f Hz, height scale %.3f)\n", h.person_id, h.name.c_str(),
                    info.clip_duration_s, info.clip_key_rate_hz, info.height_scale);
        const core::PersonPose p = sim::humans::pose_at(h, o->at_s);
        for (int j = 0; j < core::kNumJoints; ++j)
          std::printf("  %-11s %9.4f %9.4f %9.4f\n", std::string(core::joint_name(static_cast<core::Joint>(j))).c_str(),
                      p.p_world_m[j].x(), p.p_world_m[j].y(), p.p_world_m[j].z());
        if (o->coco) {
          const auto c = sim::humans::coco17_at(h, o->at_s);
          for (int i = 0; i < 17; ++i)
            std::printf("  coco %-14s %9.4f %9.4f %9.4f\n",
                        std::string(core::joint_name(core::JointSet::Coco17, i)).c_str(), c[i].x(), c[i].y(), c[i].z());
        }
      }
      if (!o->image.empty()) {
        core::io::write_png(o->image,
                            sim::humans::preview_image(people, o->at_s, parse_xyz(o->camera_at, "--camera-at"),
                                                       parse_xyz(o->look_at, "--look-at"), 960, 720));
        std::printf("# preview written to %s\n", o->image.c_str());
      }
      return 0;
    };
  }}};

}  // namespace
}  // namespace mvskel::cli
