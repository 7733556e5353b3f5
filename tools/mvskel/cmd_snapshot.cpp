// `mvskel snapshot scene.yaml -o sheet.jpg`: the first capture of every camera, with the ground-
// truth skeletons drawn on, tiled into one picture: a quick look at a scene before a long run.
#include <cmath>
#include <iostream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/skeleton_bones.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

void draw_truth(cv::Mat& img, const core::FrameTruth& truth) {
  for (const auto& p : truth.people) {
    const auto pt = [&](core::Joint j) {
      const auto& uv = p.uv_colour_px[core::index(j)];
      return cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
    };
    const auto shown = [&](core::Joint j) { return p.visibility[core::index(j)] != core::Visibility::OutOfView; };
    for (const auto& [a, b] : core::kSkeletonBones)
      if (shown(a) && shown(b)) cv::line(img, pt(a), pt(b), cv::Scalar(0, 255, 255), 2, cv::LINE_AA);
    for (int j = 0; j < core::kNumJoints; ++j) {
      const core::Joint joint = static_cast<core::Joint>(j);
      if (!shown(joint)) continue;
      // Green: visible; red: occluded by someone or something else; orange: self-occluded.
      const auto v = p.visibility[j];
      const cv::Scalar c = v == core::Visibility::Visible        ? cv::Scalar(0, 200, 0)
                           : v == core::Visibility::SelfOccluded ? cv::Scalar(0, 140, 255)
                                                                   : cv::Scalar(0, 0, 230);
      cv::circle(img, pt(joint), 4, c, cv::FILLED, cv::LINE_AA);
    }
  }
}

int run(const std::string& scene_file, const std::string& out, int width_px) {
  const sim::scene::Scene scene = sim::scene::load_scene(scene_file);
  sim::SimulatorOptions opts;
  opts.max_frames_per_camera = 1;
  sim::Simulator simulator(scene, opts);
  std::vector<cv::Mat> tiles(scene.cameras.size());
  sim::SimulatedCapture c;
  while (simulator.next(c)) {
    cv::Mat img = c.frame.colour_bgr.clone();
    draw_truth(img, c.truth);
    cv::putText(img, c.frame.camera_name, {12, 36}, cv::FONT_HERSHEY_SIMPLEX, 1.1, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    tiles[static_cast<std::size_t>(c.frame.camera_index)] = img;
  }
  const int cols = tiles.size() > 1 ? 2 : 1;
  const int rows = static_cast<int>((tiles.size() + 1) / 2);
  const cv::Size tile = tiles.front().size();
  cv::Mat sheet(rows * tile.height, cols * tile.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (std::size_t i = 0; i < tiles.size(); ++i)
    if (!tiles[i].empty() && tiles[i].size() == tile)
      tiles[i].copyTo(sheet(cv::Rect(static_cast<int>(i % 2) * tile.width, static_cast<int>(i / 2) * tile.height,
                                     tile.width, tile.height)));
  cv::Mat scaled;
  cv::resize(sheet, scaled, cv::Size(width_px, width_px * sheet.rows / sheet.cols), 0, 0, cv::INTER_AREA);
  core::io::write_jpeg(out, scaled, 90);
  std::cout << "wrote " << out << " (" << tiles.size() << " cameras)\n";
  return 0;
}

const cli::Registration reg{{"snapshot", "Render each camera's first capture with the ground-truth skeletons, tiled into one image",
  [](CLI::App& app) -> std::function<int()> {
    auto scene = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto width = std::make_shared<int>(1280);
    app.add_option("scene", *scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
    app.add_option("-o,--out", *out, "Output image (.jpg or .png)")->required();
    app.add_option("--width", *width, "Width of the picture in pixels")->check(CLI::Range(64, 8192));
    return [=] { return run(*scene, *out, *width); };
  }}};

}  // namespace
}  // namespace mvskel::cli
