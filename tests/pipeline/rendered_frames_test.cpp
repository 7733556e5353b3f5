// MoveNet on the simulator's own frames: a few captures of the default scene
// (four Kinect v2 at QHD, two people with the textured `human` body) rendered in-process, each
// skeleton matched to a GT person by 2D centroid, and the keypoint errors against the GT
// projections of the visible joints.
//
// What is compared: the GT joint is the skeleton's joint centre (hips and shoulders inside the
// body, HEAD at the nose) while MoveNet was trained on COCO's annotated surface landmarks, so part
// of the error is a definition difference, not a detector error. CHEST is synthesised by chest_2d
// (a third of the way from the hip centre to the shoulder centre).
// Reached on 12 captures (4 cameras x 3 instants, 23 GT people), errors over visible joints, as
// labelled and with the sides of left/right-mirrored people exchanged:
//   FullFrame    23/23 people, median 9.2 px, p90 19.7 px, 91 % within 20 px; 1 mirrored
//   Tiles2x1     23/23 people, median 6.2 px, p90 12.9 px, 97 % within 20 px; 0 mirrored
//   PersonCrops  23/23 people, median 4.7 px, p90 11.3 px, 98 % within 20 px; 0 mirrored
// A mirrored person is one seen from behind that MoveNet labels as if facing the camera; on the
// faceless mannequin body 3-6 of 24 people are, and the p90 is 28-47 px (docs/cnn-backend.md).
// No single view tells which way a person faces; downstream, the fusion's per-joint outlier gate
// refuses such chains and its optional left/right check relabels them (docs/fusion.md, section 4).
// The bounds below are these figures with margin. Skips without the `make models` cache.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <vector>

#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"
#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"
#include "tracker/cnn/model_fixture.hpp"

namespace mvskel::pipeline {
namespace {

const std::string kScene = MVSKEL_SOURCE_DIR "/scenes/default.yaml";

// A GT person counts as "should be found" with at least this many visible joints and this many
// mask pixels (QHD): fewer are people cut by the image border or hidden behind the other one.
constexpr int kMinVisibleJoints = 8;
constexpr int kMinMaskArea_px = 2000;

struct Figures {
  int gt_people = 0, found = 0, mirrored = 0;
  int visible_joints = 0, visible_found = 0;
  std::vector<double> errors_px;  // visible joints found on matched people, as labelled
  std::vector<double> exchanged_errors_px;  // the same with mirrored people's sides exchanged
  core::JointArray<std::vector<double>> per_joint_px{};
};

// Whether skeleton s fits person p better with left and right exchanged: summed over the visible
// left/right joints that s has on both sides.
bool fits_mirrored(const tracker::detector::Skeleton2D& s, const core::PersonView& p) {
  double as_labelled = 0.0, mirrored = 0.0;
  for (int j = 0; j < core::kNumJoints; ++j) {
    const int m = core::index(core::mirror(static_cast<core::Joint>(j)));
    if (m == j || p.visibility[j] != core::Visibility::Visible || s.confidence[j] <= 0 || s.confidence[m] <= 0)
      continue;
    as_labelled += (s.uv_px[j] - p.uv_colour_px[j]).norm();
    mirrored += (s.uv_px[m] - p.uv_colour_px[j]).norm();
  }
  return mirrored < as_labelled;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[k];
}

std::optional<Eigen::Vector2d> centroid(const tracker::detector::Skeleton2D& s) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int j = 0; j < core::kNumJoints; ++j)
    if (s.confidence[j] > 0) sum += s.uv_px[j], ++n;
  if (n == 0) return std::nullopt;
  return sum / n;
}

void score_capture(const std::vector<tracker::detector::Skeleton2D>& found, const core::FrameTruth& truth, Figures& f) {
  std::vector<bool> used(found.size(), false);
  for (const core::PersonView& p : truth.people) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero(), lo(1e9, 1e9), hi(-1e9, -1e9);
    int visible = 0;
    for (int j = 0; j < core::kNumJoints; ++j)
      if (p.visibility[j] == core::Visibility::Visible) {
        sum += p.uv_colour_px[j];
        lo = lo.cwiseMin(p.uv_colour_px[j]);
        hi = hi.cwiseMax(p.uv_colour_px[j]);
        ++visible;
      }
    if (visible < kMinVisibleJoints || p.mask_area_px < kMinMaskArea_px) continue;
    ++f.gt_people;
    const Eigen::Vector2d gt_centre = sum / visible;
    // The nearest unused skeleton whose centroid lies within half the person's joint box size.
    const double gate_px = 0.5 * (hi - lo).maxCoeff();
    int best = -1;
    double best_d = gate_px;
    for (std::size_t k = 0; k < found.size(); ++k) {
      const auto c = centroid(found[k]);
      if (used[k] || !c) continue;
      const double d = (*c - gt_centre).norm();
      if (d < best_d) best_d = d, best = static_cast<int>(k);
    }
    f.visible_joints += visible;
    if (best < 0) continue;
    used[static_cast<std::size_t>(best)] = true;
    ++f.found;
    const tracker::detector::Skeleton2D& s = found[static_cast<std::size_t>(best)];
    const bool mirrored = fits_mirrored(s, p);
    f.mirrored += mirrored ? 1 : 0;
    for (int j = 0; j < core::kNumJoints; ++j) {
      if (p.visibility[j] != core::Visibility::Visible || s.confidence[j] <= 0) continue;
      ++f.visible_found;
      const double e = (s.uv_px[j] - p.uv_colour_px[j]).norm();
      f.errors_px.push_back(e);
      f.per_joint_px[j].push_back(e);
      const int k = mirrored ? core::index(core::mirror(static_cast<core::Joint>(j))) : j;
      if (s.confidence[k] > 0) f.exchanged_errors_px.push_back((s.uv_px[k] - p.uv_colour_px[j]).norm());
    }
  }
}

// Bounds per tiling mode: what the check reached on this machine (the figures in the report and
// docs/cnn-backend.md) with margin.
struct Case {
  tracker::detector::cnn::CnnTiling tiling;
  const char* name;
  double max_median_px, max_p90_px, min_share_within_20px;
  double max_exchanged_median_px, max_exchanged_p90_px;  // mirrored people's sides exchanged
};

// The captures, rendered once for all tiling modes: one per camera at each of a few instants of
// the people's clips (shifted with the clips' time offsets, so only these captures are rendered).
std::vector<sim::SimulatedCapture>* g_captures = nullptr;

class CnnOnRenderedFrames : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    if (g_captures || !tracker::detector::cnn::test::model_cache_has("movenet-multipose.onnx")) return;
    g_captures = new std::vector<sim::SimulatedCapture>();
    const sim::scene::Scene base = sim::scene::load_scene(kScene);
    for (const double t_s : {0.0, 2.5, 5.0}) {
      sim::scene::Scene scene = base;
      for (auto& person : scene.people) person.motion.time_offset_s += t_s * person.motion.speed;
      sim::SimulatorOptions options;
      options.max_frames_per_camera = 1;
      sim::Simulator simulator(scene, options);
      sim::SimulatedCapture c;
      while (simulator.next(c)) g_captures->push_back(c);
    }
  }
};

TEST_P(CnnOnRenderedFrames, FindsThePeopleWithVisibleKeypointsNearTheGroundTruth) {
  if (!tracker::detector::cnn::test::model_cache_has("movenet-multipose.onnx"))
    GTEST_SKIP() << tracker::detector::cnn::test::missing_model_message("movenet-multipose.onnx");
  tracker::detector::cnn::CnnSettings settings;
  settings.tiling = GetParam().tiling;
  const auto backend = tracker::detector::cnn::make_cnn_backend(settings);  // MoveNet, the default model
  Figures f;
  const int captures = static_cast<int>(g_captures->size());
  for (const sim::SimulatedCapture& c : *g_captures) score_capture(backend->detect(c.frame), c.truth, f);
  ASSERT_GT(f.gt_people, 0) << "the scene shows nobody";
  const double found_share = double(f.found) / f.gt_people;
  const double keypoint_share = double(f.visible_found) / std::max(1, f.visible_joints);
  const double median = percentile(f.errors_px, 0.5), p90 = percentile(f.errors_px, 0.9);
  const double within_20px =
      double(std::count_if(f.errors_px.begin(), f.errors_px.end(), [](double e) { return e <= 20.0; })) /
      std::max<std::size_t>(1, f.errors_px.size());
  const double exchanged_median = percentile(f.exchanged_errors_px, 0.5),
               exchanged_p90 = percentile(f.exchanged_errors_px, 0.9);
  std::printf("[ rendered frames ] %s: %d captures, GT people found %d/%d (%.0f %%), visible keypoints found %d/%d "
              "(%.0f %%), error median %.1f px, p90 %.1f px, %.0f %% within 20 px\n"
              "    left/right mirrored: %d of %d people; with their sides exchanged: median %.1f px, p90 %.1f px\n",
              GetParam().name, captures, f.found, f.gt_people, 100 * found_share, f.visible_found, f.visible_joints,
              100 * keypoint_share, median, p90, 100 * within_20px, f.mirrored, f.found, exchanged_median, exchanged_p90);
  for (int j = 0; j < core::kNumJoints; ++j)
    if (!f.per_joint_px[j].empty())
      std::printf("    %-11s n=%2zu median %5.1f px  p90 %5.1f px\n",
                  std::string(core::joint_name(static_cast<core::Joint>(j))).c_str(), f.per_joint_px[j].size(),
                  percentile(f.per_joint_px[j], 0.5), percentile(f.per_joint_px[j], 0.9));
  EXPECT_GE(found_share, 0.9);
  EXPECT_GE(keypoint_share, 0.9);
  EXPECT_LE(median, GetParam().max_median_px);
  EXPECT_LE(p90, GetParam().max_p90_px);
  EXPECT_GE(within_20px, GetParam().min_share_within_20px);
  EXPECT_LE(exchanged_median, GetParam().max_exchanged_median_px);
  EXPECT_LE(exchanged_p90, GetParam().max_exchanged_p90_px);
  EXPECT_LE(f.mirrored, f.found / 8) << "people seen from behind labelled as facing the camera";
}

INSTANTIATE_TEST_SUITE_P(
    Cnn, CnnOnRenderedFrames,
    ::testing::Values(Case{tracker::detector::cnn::CnnTiling::FullFrame, "FullFrame", 14.0, 35.0, 0.8, 13.0, 32.0},
                      Case{tracker::detector::cnn::CnnTiling::Tiles2x1, "Tiles2x1", 10.0, 25.0, 0.85, 10.0, 25.0},
                      Case{tracker::detector::cnn::CnnTiling::PersonCrops, "PersonCrops", 8.0, 22.0, 0.9, 8.0, 22.0}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mvskel::pipeline
