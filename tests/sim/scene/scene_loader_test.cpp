// Good scene files: defaults, camera defaults and overrides, presets, poses, calibration import,
// path resolution, people and the sections kept for the tracker.
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "mvskel/core/io/iai_kinect2.hpp"
#include "mvskel/core/transform.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"
#include "scene_test_util.hpp"

namespace mvskel::sim::scene {
namespace {

using test::kCamera;
using test::parse;

std::string fmt_double(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void expect_same_camera(const core::PinholeCamera& a, const core::PinholeCamera& b) {
  EXPECT_EQ(a.width_px, b.width_px);
  EXPECT_EQ(a.height_px, b.height_px);
  EXPECT_DOUBLE_EQ(a.fx_px, b.fx_px);
  EXPECT_DOUBLE_EQ(a.fy_px, b.fy_px);
  EXPECT_DOUBLE_EQ(a.cx_px, b.cx_px);
  EXPECT_DOUBLE_EQ(a.cy_px, b.cy_px);
  EXPECT_DOUBLE_EQ(a.distortion.k1, b.distortion.k1);
  EXPECT_DOUBLE_EQ(a.distortion.k2, b.distortion.k2);
  EXPECT_DOUBLE_EQ(a.distortion.p1, b.distortion.p1);
  EXPECT_DOUBLE_EQ(a.distortion.p2, b.distortion.p2);
  EXPECT_DOUBLE_EQ(a.distortion.k3, b.distortion.k3);
}

TEST(SceneLoader, AMinimalSceneGetsTheDocumentedDefaults) {
  const Scene s = parse(kCamera);
  EXPECT_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.room.size_m, Eigen::Vector2d(6, 6));
  EXPECT_EQ(s.room.wall_height_m, 3.0);
  EXPECT_TRUE(s.room.walls);
  EXPECT_TRUE(s.people.empty());
  ASSERT_EQ(s.cameras.size(), 1u);
  const SceneCamera& c = s.cameras[0];
  EXPECT_EQ(c.name, "C0");
  const core::KinectCalibration preset = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  expect_same_camera(c.calib.colour, preset.colour);
  expect_same_camera(c.calib.depth, preset.depth);
  EXPECT_EQ(c.calib.T_colour_depth.matrix(), preset.T_colour_depth.matrix());
  EXPECT_LT((c.T_world_colour.matrix() - core::look_at({-2, -2, 2}, {0, 0, 1}).matrix()).norm(), 1e-15);
  EXPECT_EQ(c.clock.rate_hz, 30.0);
  EXPECT_EQ(c.clock.offset_s, 0.0);
  EXPECT_EQ(c.clock.drop_probability, 0.0);
  EXPECT_EQ(c.sensor.preset, "kinect_v2");
  EXPECT_EQ(c.sensor.depth.max_range_m, sensor::sensor_preset("kinect_v2")->depth.max_range_m);
  EXPECT_EQ(c.calibration_error.rotation_deg, 0.0);
  EXPECT_EQ(c.calibration_error.focal_scale, 1.0);
  EXPECT_EQ(c.mark.line, 2);
  EXPECT_FALSE(s.detector.IsDefined() && !s.detector.IsNull());
  EXPECT_EQ(s.path, "scene.yaml");
}

TEST(SceneLoader, TopLevelRoomAndFurniture) {
  const Scene s = parse(
      "duration_s: 2.5\nseed: 18446744073709551615\n"
      "room:\n  size_m: [5, 7]\n  wall_height_m: 2.5\n  walls: true\n  floor_colour: [1, 2, 3]\n"
      "  wall_colour: [4, 5, 6]\n  furniture:\n    - {centre_xy_m: [1, 2], size_m: [0.8, 1.2, 0.75], heading_deg: 30, "
      "colour: [7, 8, 9]}\n" +
      std::string(kCamera));
  EXPECT_EQ(s.duration_s, 2.5);
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_EQ(s.room.size_m, Eigen::Vector2d(5, 7));
  EXPECT_EQ(s.room.wall_height_m, 2.5);
  EXPECT_EQ(s.room.floor_colour, (Rgb8{1, 2, 3}));
  EXPECT_EQ(s.room.wall_colour, (Rgb8{4, 5, 6}));
  ASSERT_EQ(s.room.furniture.size(), 1u);
  EXPECT_EQ(s.room.furniture[0].centre_xy_m, Eigen::Vector2d(1, 2));
  EXPECT_EQ(s.room.furniture[0].size_m, Eigen::Vector3d(0.8, 1.2, 0.75));
  EXPECT_EQ(s.room.furniture[0].heading_deg, 30.0);
  EXPECT_EQ(s.room.furniture[0].colour, (Rgb8{7, 8, 9}));
}

TEST(SceneLoader, CameraDefaultsApplyFieldByFieldAndCamerasOverrideThem) {
  const Scene s = parse(
      "camera_defaults:\n"
      "  model: {preset: kinect_v2, colour_resolution: full}\n"
      "  clock: {rate_hz: 15, jitter_s: 0.002}\n"
      "  sensor: {preset: kinect_v2_harsh, depth: {axial_scale: 3}}\n"
      "  calibration_error: {rotation_deg: 0.5}\n"
      "cameras:\n"
      "  - name: A\n"
      "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n"
      "  - name: B\n"
      "    pose: {position: [2, -2, 2], look_at: [0, 0, 1]}\n"
      "    model: kinect_v2\n"
      "    clock: {offset_s: 0.01}\n"
      "    sensor: {depth: {flying_pixels: false}}\n"
      "    calibration_error: {translation_m: 0.02}\n"
      "  - name: C\n"
      "    pose: {position: [2, 2, 2], look_at: [0, 0, 1]}\n"
      "    sensor: ideal\n");
  ASSERT_EQ(s.cameras.size(), 3u);
  const auto& a = s.cameras[0];
  const auto& b = s.cameras[1];
  const auto& c = s.cameras[2];
  EXPECT_EQ(a.calib.colour.width_px, 1920);  // defaults' model
  EXPECT_EQ(b.calib.colour.width_px, 960);   // own model replaces it
  EXPECT_EQ(a.clock.rate_hz, 15.0);
  EXPECT_EQ(b.clock.rate_hz, 15.0);  // kept from the defaults...
  EXPECT_EQ(b.clock.jitter_s, 0.002);
  EXPECT_EQ(b.clock.offset_s, 0.01);  // ...next to its own field
  const sensor::SensorModelParams harsh = *sensor::sensor_preset("kinect_v2_harsh");
  EXPECT_EQ(a.sensor.preset, "kinect_v2_harsh");
  EXPECT_EQ(a.sensor.depth.axial_scale, 3.0);
  EXPECT_EQ(a.sensor.depth.hole_probability, harsh.depth.hole_probability);
  EXPECT_EQ(b.sensor.depth.axial_scale, 3.0);  // override on top of the defaults' sensor
  EXPECT_FALSE(b.sensor.depth.flying_pixels);
  EXPECT_TRUE(a.sensor.depth.flying_pixels);
  EXPECT_EQ(c.sensor.preset, "ideal");  // a preset replaces everything
  EXPECT_FALSE(c.sensor.depth.axial);
  EXPECT_EQ(c.sensor.depth.axial_scale, 1.0);
  EXPECT_EQ(b.calibration_error.rotation_deg, 0.5);
  EXPECT_EQ(b.calibration_error.translation_m, 0.02);
}

TEST(SceneLoader, SensorOverridesReachEveryField) {
  const Scene s = parse(std::string(kCamera) +
                        "    sensor:\n      preset: ideal\n"
                        "      depth: {axial: true, axial_a0_mm: 2.5, lateral_sigma_mm: 0, min_range_m: 0.3, "
                        "max_range_m: 8, grazing_angle_deg: 75, distance_bias: true, bias_per_m: -0.02}\n"
                        "      colour: {enabled: true, read_noise_sigma: 3}\n");
  const auto& d = s.cameras[0].sensor.depth;
  EXPECT_TRUE(d.axial);
  EXPECT_EQ(d.axial_a0_mm, 2.5);
  EXPECT_EQ(d.lateral_sigma_mm, 0.0);
  EXPECT_FALSE(d.lateral);  // untouched: as the ideal preset has it
  EXPECT_EQ(d.min_range_m, 0.3);
  EXPECT_EQ(d.max_range_m, 8.0);
  EXPECT_EQ(d.grazing_angle_deg, 75.0);
  EXPECT_TRUE(d.distance_bias);
  EXPECT_EQ(d.bias_per_m, -0.02);
  EXPECT_TRUE(s.cameras[0].sensor.colour.enabled);
  EXPECT_EQ(s.cameras[0].sensor.colour.read_noise_sigma, 3.0);
}

TEST(SceneLoader, ClockFields) {
  const Scene s = parse(std::string(kCamera) +
                        "    clock: {rate_hz: 29.97, offset_s: 0.013, jitter_s: 0.0005, drop_probability: 0.02, "
                        "colour_depth_offset_s: -0.004}\n");
  const auto& c = s.cameras[0].clock;
  EXPECT_EQ(c.rate_hz, 29.97);
  EXPECT_EQ(c.offset_s, 0.013);
  EXPECT_EQ(c.jitter_s, 0.0005);
  EXPECT_EQ(c.drop_probability, 0.02);
  EXPECT_EQ(c.colour_depth_offset_s, -0.004);
}

TEST(SceneLoader, PoseAsA4x4Matrix) {
  const core::Isometry3 T = core::look_at({1, -2, 2.2}, {0, 0, 1});
  std::string rows;
  for (int r = 0; r < 4; ++r) {
    rows += r ? ", [" : "[";
    for (int c = 0; c < 4; ++c) rows += (c ? ", " : "") + fmt_double(T.matrix()(r, c));
    rows += "]";
  }
  const Scene s = parse("cameras:\n  - name: M\n    pose:\n      matrix: [" + rows + "]\n");
  EXPECT_LT((s.cameras[0].T_world_colour.matrix() - T.matrix()).norm(), 1e-12);
}

TEST(SceneLoader, UpVectorOrientsTheImage) {
  // Looking straight down needs an explicit up; world +y then points up in the image (camera -y).
  const Scene s = parse("cameras:\n  - name: D\n    pose: {position: [0, 0, 2.9], look_at: [0, 0, 0], up: [0, 1, 0]}\n");
  const Eigen::Matrix3d R = s.cameras[0].T_world_colour.linear();
  EXPECT_LT((R.col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((R.col(1) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
}

TEST(SceneLoader, ExplicitIntrinsicsDistortionAndExtrinsic) {
  const Scene s = parse(
      "cameras:\n  - name: X\n    model:\n"
      "      colour: {width_px: 640, height_px: 480, fx_px: 520, fy_px: 521, cx_px: 319.5, cy_px: 239.5,\n"
      "               distortion: [0.01, -0.02, 0.001, 0.002, 0.003]}\n"
      "      depth: {width_px: 512, height_px: 424, fx_px: 365, fy_px: 366, cx_px: 256, cy_px: 212}\n"
      "      T_colour_depth: [[1, 0, 0, -0.05], [0, 1, 0, 0], [0, 0, 1, 0.001], [0, 0, 0, 1]]\n"
      "      depth_shift_m: -0.02\n"
      "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n");
  const core::KinectCalibration& k = s.cameras[0].calib;
  expect_same_camera(k.colour,
                     core::PinholeCamera{640, 480, 520, 521, 319.5, 239.5, {0.01, -0.02, 0.001, 0.002, 0.003}});
  expect_same_camera(k.depth, core::PinholeCamera{512, 424, 365, 366, 256, 212, {}});
  EXPECT_EQ(k.T_colour_depth.translation(), Eigen::Vector3d(-0.05, 0, 0.001));
  EXPECT_EQ(k.T_colour_depth.linear(), Eigen::Matrix3d::Identity());
  EXPECT_EQ(k.depth_shift_m, -0.02);
}

TEST(SceneLoader, FullResolutionPreset) {
  const Scene s = parse(
      "cameras:\n  - name: F\n    model: {preset: kinect_v2, colour_resolution: full}\n"
      "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n");
  expect_same_camera(s.cameras[0].calib.colour, core::kinect_v2_preset(core::ColourResolution::Full1080p).colour);
}

TEST(SceneLoader, Iaikinect2CalibrationDirectoryRelativeToTheScene) {
  const Scene s = parse(
      "cameras:\n  - name: U\n    model: {calibration: ../iai_kinect2/001530565347}\n"
      "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n");
  core::io::IaiKinect2ReadOptions qhd;
  qhd.colour_resolution = core::ColourResolution::QHD540p;  // the scene default
  const core::KinectCalibration expected =
      core::io::read_iai_kinect2(test::fixtures_dir() / "../iai_kinect2/001530565347", qhd);
  const core::KinectCalibration& k = s.cameras[0].calib;
  expect_same_camera(k.colour, expected.colour);
  expect_same_camera(k.depth, expected.depth);
  EXPECT_EQ(k.T_colour_depth.matrix(), expected.T_colour_depth.matrix());
  EXPECT_EQ(k.depth_shift_m, expected.depth_shift_m);
  EXPECT_EQ(k.colour.width_px, 960);
}

TEST(SceneLoader, PathsResolveAgainstTheSceneFolderAssimpAndAbsolute) {
  const std::string rig_abs = (test::fixtures_dir() / "rigs" / "test_rig.yaml").string();
  const Scene s = parse(std::string(kCamera) +
                        "people:\n"
                        "  - name: A\n    motion: {clip: \"assimp:BVH/01_01.bvh\", rig_map: rigs/test_rig.yaml}\n"
                        "  - name: B\n    motion: {clip: \"assimp:BVH/../BVH/01_03.bvh\", rig_map: \"" + rig_abs + "\"}\n"
                        "  - name: C\n    motion: {clip: \"" MVSKEL_ASSIMP_MODELS_DIR "/BVH/Boxing_Toes.bvh\"}\n");
  const std::filesystem::path assimp(MVSKEL_ASSIMP_MODELS_DIR);
  EXPECT_EQ(s.people[0].motion.clip, (assimp / "BVH/01_01.bvh").lexically_normal());
  EXPECT_EQ(s.people[0].motion.rig_map, (test::fixtures_dir() / "rigs/test_rig.yaml").lexically_normal());
  EXPECT_EQ(s.people[1].motion.clip, (assimp / "BVH/01_03.bvh").lexically_normal());
  EXPECT_EQ(s.people[1].motion.rig_map, std::filesystem::path(rig_abs).lexically_normal());
  EXPECT_EQ(s.people[2].motion.clip, (assimp / "BVH/Boxing_Toes.bvh").lexically_normal());
  EXPECT_TRUE(s.people[2].motion.rig_map.empty());
}

TEST(SceneLoader, LoadSceneResolvesAgainstTheFilesFolderNotTheWorkingDirectory) {
  const std::filesystem::path file = test::fixtures_dir() / "relative_paths.yaml";
  const Scene s = load_scene(file);
  EXPECT_EQ(s.path, file);
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].calib.colour.width_px, 1920);
  EXPECT_DOUBLE_EQ(s.cameras[0].calib.colour.fx_px, 1.0664507059299046e+03);
  EXPECT_EQ(s.people[0].motion.rig_map, (test::fixtures_dir() / "rigs/test_rig.yaml").lexically_normal());
}

TEST(SceneLoader, ErrorsFromAFileNameTheFileAsGiven) {
  try {
    load_scene(test::fixtures_dir() / "bad_rate.yaml");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, (test::fixtures_dir() / "bad_rate.yaml").string());
    EXPECT_EQ(e.where().line, 5);
    EXPECT_EQ(e.where().column, 22);
  }
  EXPECT_THROW(load_scene(test::fixtures_dir() / "no_such_scene.yaml"), core::InputError);
}

TEST(SceneLoader, PeopleBodiesMotionPlacementAndAppearance) {
  const Scene s = parse(std::string(kCamera) +
                        "people:\n"
                        "  - name: A\n"
                        "    body: {kind: human, height_m: 1.6, girth: 1.2, max_triangles: 5000}\n"
                        "    motion: {clip: \"assimp:BVH/01_01.bvh\", time_offset_s: 2.5, speed: 0.5, loop: false, "
                        "unit_scale: 0.056444}\n"
                        "    placement: {xy_m: [1, -1], heading_deg: 90, keep_root_translation: false}\n"
                        "    appearance: {skin: [1, 2, 3], shirt: [4, 5, 6], trousers: [7, 8, 9], shoes: [10, 11, 12], "
                        "hair: [13, 14, 15]}\n"
                        "  - name: B\n"
                        "    body: {kind: asset, asset: \"assimp:BVH/01_03.bvh\"}\n"
                        "    motion: {clip: \"assimp:BVH/01_03.bvh\"}\n"
                        "    placement:\n      path:\n        - {t_s: 0, xy_m: [-2, 0]}\n        - {t_s: 4, xy_m: [2, 0.5]}\n"
                        "  - name: C\n    motion: {clip: \"assimp:BVH/01_03.bvh\"}\n");
  ASSERT_EQ(s.people.size(), 3u);
  const humans::PersonSpec& a = s.people[0];
  EXPECT_EQ(a.id, 0);
  EXPECT_EQ(a.body.kind, humans::BodyKind::Human);
  EXPECT_EQ(a.body.asset, (std::filesystem::path(MVSKEL_ASSIMP_MODELS_DIR) / "Collada/human.zae").lexically_normal());
  EXPECT_EQ(a.body.height_m, 1.6);
  EXPECT_EQ(a.body.girth, 1.2);
  EXPECT_EQ(a.body.max_triangles, 5000);
  EXPECT_EQ(a.motion.time_offset_s, 2.5);
  EXPECT_EQ(a.motion.speed, 0.5);
  EXPECT_FALSE(a.motion.loop);
  EXPECT_EQ(a.motion.unit_scale, 0.056444);
  EXPECT_EQ(a.placement.xy_m, Eigen::Vector2d(1, -1));
  EXPECT_EQ(a.placement.heading_deg, 90.0);
  EXPECT_FALSE(a.placement.keep_root_translation);
  EXPECT_EQ(a.appearance.skin, (Rgb8{1, 2, 3}));
  EXPECT_EQ(a.appearance.hair, (Rgb8{13, 14, 15}));
  const humans::PersonSpec& b = s.people[1];
  EXPECT_EQ(b.id, 1);
  EXPECT_EQ(b.body.kind, humans::BodyKind::Asset);
  ASSERT_EQ(b.placement.path.size(), 2u);
  EXPECT_EQ(b.placement.path[1].t_s, 4.0);
  EXPECT_EQ(b.placement.path[1].xy_m, Eigen::Vector2d(2, 0.5));
  EXPECT_EQ(b.placement.xy_m, Eigen::Vector2d(-2, 0));  // where the path starts
  const humans::PersonSpec& c = s.people[2];
  EXPECT_EQ(c.body.kind, humans::BodyKind::Mannequin);
  EXPECT_TRUE(c.body.asset.empty());
  EXPECT_TRUE(c.motion.loop);
  EXPECT_EQ(c.mark.line, 17);
  // Without an appearance, people get different clothes.
  EXPECT_NE(b.appearance.shirt, c.appearance.shirt);
}

TEST(SceneLoader, DetectorAndTrackerSectionsAreKeptWithTheirMarks) {
  const Scene s = parse(std::string(kCamera) + "detector:\n  backend: simulated\n  min_confidence: 0.5\ntracker: {gate: 3}\n");
  ASSERT_TRUE(s.detector.IsMap());
  EXPECT_EQ(s.detector["backend"].as<std::string>(), "simulated");
  EXPECT_EQ(s.detector["min_confidence"].Mark().line + 1, 6);
  ASSERT_TRUE(s.tracker.IsMap());
  EXPECT_EQ(s.tracker["gate"].as<int>(), 3);
  const Scene empty = parse(std::string(kCamera) + "detector:\n");
  EXPECT_TRUE(empty.detector.IsNull());
}

TEST(SceneLoader, CalibrationErrorReachesTheTrackerRig) {
  const Scene s = parse(std::string(kCamera) +
                        "    calibration_error: {rotation_deg: 2, translation_m: 0.05, focal_scale: 1.01}\n");
  const core::CameraRig truth = s.true_rig(), handed = s.tracker_rig();
  EXPECT_NEAR(core::rotation_angle_between(truth.cameras[0].T_world_colour, handed.cameras[0].T_world_colour) * 180 /
                  std::numbers::pi,
              2.0, 1e-9);
  EXPECT_NEAR(core::translation_between(truth.cameras[0].T_world_colour, handed.cameras[0].T_world_colour), 0.05,
              1e-12);
  EXPECT_NEAR(handed.cameras[0].calib.colour.fx_px / truth.cameras[0].calib.colour.fx_px, 1.01, 1e-12);
}

TEST(SceneLoader, WallsOffAllowsCamerasOutsideTheFloor) {
  const Scene s = parse("room: {walls: false}\ncameras:\n  - name: far\n    pose: {position: [6, 0, 1.5], look_at: [0, 0, 1]}\n");
  EXPECT_EQ(s.cameras[0].T_world_colour.translation(), Eigen::Vector3d(6, 0, 1.5));
}

TEST(SceneLoader, SameTextSameScene) {
  const std::string text = std::string(kCamera) + "people:\n  - name: A\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n";
  const Scene a = parse(text), b = parse(text);
  EXPECT_EQ(a.cameras[0].T_world_colour.matrix(), b.cameras[0].T_world_colour.matrix());
  EXPECT_EQ(a.people[0].appearance.shirt, b.people[0].appearance.shirt);
}

}  // namespace
}  // namespace mvskel::sim::scene
