// Bad scene files: each one error line `scene.yaml:LINE:COL: message`, pointing at the culprit.
#include <set>

#include <gtest/gtest.h>

#include "scene_test_util.hpp"

namespace mvskel::sim::scene {
namespace {

using test::failure_of;
using test::kCamera;

struct BadScene {
  const char* name;
  std::string text;
  int line, column;
  const char* fragment;
};

// Line and column (1-based) are where the offending key or value starts.
const std::vector<BadScene>& bad_scenes() {
  static const std::vector<BadScene> cases = {
      {"malformed_yaml", std::string(kCamera) + "people: [\n", 5, 1, "YAML syntax error"},
      {"bad_indentation", "duration_s: 5\n  seed: 2\n", 2, 7, "YAML syntax error: illegal map value"},
      {"empty_file", "", 1, 1, "the file is empty"},
      {"comment_only_file", "# a scene\n\n", 1, 1, "the file is empty"},
      {"top_level_not_a_map", "- 1\n- 2\n", 1, 1, "expected a mapping"},
      {"unknown_top_level_key", std::string("camras: []\n"), 1, 1,
       "unknown key 'camras' (did you mean 'cameras'? valid keys: duration_s, seed, room"},
      {"no_cameras_key", "duration_s: 3\n", 1, 1, "missing required key 'cameras'"},
      {"empty_camera_list", "duration_s: 3\ncameras: []\n", 2, 10, "a scene needs at least one camera"},
      {"duration_zero", "duration_s: 0\n" + std::string(kCamera), 1, 13, "duration_s: must be in (0, 3600], got 0"},
      {"duration_wrong_type", "duration_s: ten\n" + std::string(kCamera), 1, 13,
       "duration_s: expected a number, got 'ten'"},
      {"duration_quoted", "duration_s: \"10\"\n" + std::string(kCamera), 1, 13, "got the string \"10\""},
      {"seed_negative", "seed: -4\n" + std::string(kCamera), 1, 7, "seed: expected a non-negative integer"},
      {"duplicate_top_level_key", "duration_s: 3\nduration_s: 4\n" + std::string(kCamera), 2, 1,
       "duplicate key 'duration_s' (first at line 1)"},
      {"unknown_camera_key",
       "cameras:\n  - name: C0\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n    fps: 30\n", 4, 5,
       "unknown key 'fps' in cameras[0]"},
      {"camera_without_name", "cameras:\n  - pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n", 2, 5,
       "cameras[0]: missing required key 'name'"},
      {"camera_name_with_comma", "cameras:\n  - name: a,b\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n", 2,
       11, "may hold only letters, digits"},
      {"duplicate_camera_name",
       std::string(kCamera) + "  - name: C0\n    pose: {position: [2, 2, 2], look_at: [0, 0, 1]}\n", 4, 11,
       "duplicate camera name 'C0' (first at line 2)"},
      {"rate_zero", std::string(kCamera) + "    clock: {rate_hz: 0}\n", 4, 22,
       "cameras[0].clock.rate_hz: must be in (0, 1000], got 0"},
      {"rate_negative", std::string(kCamera) + "    clock:\n      rate_hz: -30\n", 5, 16, "must be in (0, 1000]"},
      {"unknown_clock_key", std::string(kCamera) + "    clock:\n      rate: 30\n", 5, 7,
       "unknown key 'rate' in cameras[0].clock (did you mean 'rate_hz'?"},
      {"drop_probability_above_one", std::string(kCamera) + "    clock: {drop_probability: 1.5}\n", 4, 31,
       "drop_probability: must be in [0, 1], got 1.5"},
      {"jitter_negative", std::string(kCamera) + "    clock: {jitter_s: -0.001}\n", 4, 23, "jitter_s: must be in [0, 1]"},
      {"camera_outside_room", "cameras:\n  - name: C0\n    pose:\n      position: [3.5, 0, 2]\n      look_at: [0, 0, 1]\n",
       4, 17, "is outside the room"},
      {"camera_inside_wall", "cameras:\n  - name: C0\n    pose:\n      position: [2.98, 0, 2]\n      look_at: [0, 0, 1]\n",
       4, 17, "is inside a wall"},
      {"camera_at_the_wall_top",
       "cameras:\n  - name: C0\n    pose:\n      position: [0, 0, 2.99]\n      look_at: [0, 1, 0]\n", 4, 17,
       "is at the top of the walls"},
      {"camera_below_floor_without_walls",
       "room: {walls: false}\ncameras:\n  - name: C0\n    pose:\n      position: [0, 0, -1]\n      look_at: [0, 1, 0]\n",
       5, 17, "is below the floor"},
      {"look_at_equals_position",
       "cameras:\n  - name: C0\n    pose:\n      position: [1, 1, 2]\n      look_at: [1, 1, 2]\n", 5, 16,
       "look_at equals the camera position"},
      {"up_parallel_to_view",
       "cameras:\n  - name: C0\n    pose:\n      position: [0, 0, 2.5]\n      look_at: [0, 0, 0]\n      up: [0, 0, 1]\n",
       6, 11, "is parallel to the viewing direction"},
      {"default_up_parallel_to_view",
       "cameras:\n  - name: C0\n    pose:\n      position: [0, 0, 2.5]\n      look_at: [0, 0, 0]\n", 5, 16,
       "is parallel to the viewing direction"},
      {"position_wrong_size", "cameras:\n  - name: C0\n    pose:\n      position: [1, 2]\n      look_at: [0, 0, 1]\n", 4,
       17, "expected a sequence of 3 numbers, got 2 elements"},
      {"pose_matrix_not_rigid",
       "cameras:\n  - name: C0\n    pose:\n      matrix: [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]]\n", 4, 15,
       "rotation part is not a proper rotation"},
      {"pose_matrix_and_position",
       "cameras:\n  - name: C0\n    pose:\n      matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1]\n      position: [0, 0, 1]\n",
       4, 7, "give either 'matrix' or 'position'"},
      {"unknown_model_preset", "cameras:\n  - name: C0\n    model: kinect_v1\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       3, 12, "unknown camera model preset 'kinect_v1'"},
      {"model_preset_and_intrinsics",
       "cameras:\n  - name: C0\n    model:\n      preset: kinect_v2\n      colour: {width_px: 10}\n"
       "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       4, 7, "give exactly one of 'preset', 'calibration'"},
      {"bad_colour_resolution",
       "cameras:\n  - name: C0\n    model: {preset: kinect_v2, colour_resolution: hd}\n"
       "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       3, 51, "unknown value 'hd' (did you mean 'qhd'? valid: qhd, full)"},
      {"colour_resolution_with_explicit_intrinsics",
       "cameras:\n  - name: C0\n    model:\n      colour_resolution: full\n"
       "      colour: {width_px: 640, height_px: 480, fx_px: 500, fy_px: 500, cx_px: 320, cy_px: 240}\n"
       "      depth: {width_px: 512, height_px: 424, fx_px: 365, fy_px: 365, cx_px: 256, cy_px: 212}\n"
       "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       4, 26, "colour_resolution: has no effect here"},
      {"principal_point_outside_image",
       "cameras:\n  - name: C0\n    model:\n"
       "      colour: {width_px: 640, height_px: 480, fx_px: 500, fy_px: 500, cx_px: 700, cy_px: 240}\n"
       "      depth: {width_px: 512, height_px: 424, fx_px: 365, fy_px: 365, cx_px: 256, cy_px: 212}\n"
       "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       4, 78, "cx_px: must be in [0, 640), got 700"},
      {"distortion_folds_back",
       "cameras:\n  - name: C0\n    model:\n"
       "      colour: {width_px: 640, height_px: 480, fx_px: 300, fy_px: 300, cx_px: 320, cy_px: 240,\n"
       "               distortion: [-0.9, 0, 0, 0, 0]}\n"
       "      depth: {width_px: 512, height_px: 424, fx_px: 365, fy_px: 365, cx_px: 256, cy_px: 212}\n"
       "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       4, 15, "distortion cannot be inverted"},
      {"calibration_dir_missing",
       "cameras:\n  - name: C0\n    model: {calibration: calib/nowhere}\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       3, 26, "directory not found"},
      {"calibration_dir_incomplete",
       "cameras:\n  - name: C0\n    model: {calibration: rigs}\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n",
       3, 26, "calib_color.yaml: missing calibration file"},
      {"unknown_sensor_preset", std::string(kCamera) + "    sensor: kinect_v3\n", 4, 13,
       "unknown sensor preset 'kinect_v3' (valid: ideal, kinect_v2, kinect_v2_harsh)"},
      {"unknown_sensor_override", std::string(kCamera) + "    sensor:\n      depth: {axial_scael: 2}\n", 5, 15,
       "unknown key 'axial_scael' in cameras[0].sensor.depth (did you mean 'axial_scale'?"},
      {"sensor_override_wrong_type", std::string(kCamera) + "    sensor:\n      depth: {flying_pixels: 0.5}\n", 5, 30,
       "flying_pixels: expected true or false"},
      {"sensor_probability_above_one", std::string(kCamera) + "    sensor: {depth: {hole_probability: 2}}\n", 4, 40,
       "hole_probability: must be in [0, 1], got 2"},
      {"sensor_range_inverted", std::string(kCamera) + "    sensor:\n      depth: {min_range_m: 3, max_range_m: 2}\n", 5,
       14, "min_range_m (3) must be below max_range_m (2)"},
      {"calibration_error_negative", std::string(kCamera) + "    calibration_error: {rotation_deg: -1}\n", 4, 39,
       "rotation_deg: must be in [0, 180]"},
      {"camera_defaults_unknown_key", "camera_defaults:\n  pose: {position: [0, 0, 1]}\n" + std::string(kCamera), 2, 3,
       "unknown key 'pose' in camera_defaults"},
      {"room_size_negative", "room: {size_m: [-5, 5]}\n" + std::string(kCamera), 1, 17,
       "room.size_m[0]: must be in [0.5, 100], got -5"},
      {"room_colour_out_of_range", "room:\n  floor_colour: [10, 300, 10]\n" + std::string(kCamera), 2, 22,
       "room.floor_colour[1]: must be in [0, 255], got 300"},
      {"furniture_outside_room", "room:\n  furniture:\n    - {centre_xy_m: [4, 0], size_m: [1, 1, 1]}\n" + std::string(kCamera),
       3, 21, "outside the room's walls"},
      {"people_not_a_list", std::string(kCamera) + "people: {name: P0}\n", 4, 9, "people: expected a sequence"},
      {"person_without_motion", std::string(kCamera) + "people:\n  - name: P0\n", 5, 5,
       "people[0]: missing required key 'motion'"},
      {"clip_missing", std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: clips/none.bvh}\n", 6, 20,
       "people[0].motion.clip: file not found:"},
      {"assimp_clip_missing", std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: \"assimp:BVH/02_01.bvh\"}\n",
       6, 20, "('assimp:' is"},
      {"rig_map_missing",
       std::string(kCamera) +
           "people:\n  - name: P0\n    motion:\n      clip: \"assimp:BVH/01_01.bvh\"\n      rig_map: rigs/none.yaml\n",
       8, 16, "rig_map: file not found"},
      {"duplicate_person_name",
       std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n"
                              "  - name: P0\n    motion: {clip: \"assimp:BVH/01_03.bvh\"}\n",
       7, 11, "duplicate person name 'P0' (first at line 5)"},
      {"unknown_body_kind",
       std::string(kCamera) + "people:\n  - name: P0\n    body: {kind: robot}\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n",
       6, 18, "unknown value 'robot' (valid: mannequin, human, asset)"},
      {"asset_body_without_asset",
       std::string(kCamera) + "people:\n  - name: P0\n    body: {kind: asset}\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n",
       6, 11, "kind: asset needs 'asset:"},
      {"height_out_of_range",
       std::string(kCamera) + "people:\n  - name: P0\n    body: {height_m: 17.5}\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n",
       6, 22, "height_m: must be in [0.5, 2.5], got 17.5"},
      {"speed_zero", std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: \"assimp:BVH/01_01.bvh\", speed: 0}\n", 6,
       51, "speed: must be in (0, 10], got 0"},
      {"person_outside_room",
       std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n"
                              "    placement: {xy_m: [0, 3.2]}\n",
       7, 23, "outside the room's walls"},
      {"path_times_not_increasing",
       std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n"
                              "    placement:\n      path:\n        - {t_s: 2, xy_m: [0, 0]}\n        - {t_s: 1, xy_m: [1, 0]}\n",
       10, 17, "waypoint times must increase (previous t_s 2)"},
      {"path_with_one_waypoint",
       std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n"
                              "    placement:\n      path: [{t_s: 0, xy_m: [0, 0]}]\n",
       8, 13, "a path needs at least two waypoints"},
      {"path_and_xy", std::string(kCamera) + "people:\n  - name: P0\n    motion: {clip: \"assimp:BVH/01_01.bvh\"}\n"
                                              "    placement:\n      xy_m: [0, 0]\n      path: []\n",
       8, 7, "give either 'xy_m' or 'path'"},
      {"detector_not_a_map", std::string(kCamera) + "detector: openpose\n", 4, 11,
       "detector: expected a mapping of settings"},
      {"tracker_not_a_map", std::string(kCamera) + "tracker: [1, 2]\n", 4, 10, "tracker: expected a mapping of settings"},
      // Limits: names are folder names of a rendered run, people bounded, nesting bounded.
      {"camera_name_too_long",
       "cameras:\n  - name: " + std::string(65, 'C') + "\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n", 2, 11,
       "name of 65 characters is longer than 64"},
      {"camera_named_like_a_render_file",
       "cameras:\n  - name: rig.yaml\n    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n", 2, 11,
       "camera name 'rig.yaml' is the name of a file of a rendered folder"},
      {"too_many_people", std::string(kCamera) + "people: [" + [] {
         std::string items;
         for (int i = 0; i < 257; ++i) items += "p, ";
         return items;
       }() + "]\n",
       4, 9, "257 people, more than the limit of 256"},
      {"nested_too_deep", std::string(kCamera) + "room: " + std::string(100, '[') + "\n", 4, 70,
       "nested more than 64 levels deep"},
  };
  return cases;
}

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, GivesOneErrorLineAtTheCulprit) {
  const BadScene& c = GetParam();
  const test::Failure f = failure_of(c.text);
  ASSERT_TRUE(f.thrown) << "accepted:\n" << c.text;
  EXPECT_EQ(f.where.file, "scene.yaml");
  EXPECT_EQ(f.where.line, c.line) << f.what;
  EXPECT_EQ(f.where.column, c.column) << f.what;
  EXPECT_NE(f.message.find(c.fragment), std::string::npos) << "message: " << f.message << "\nwanted: " << c.fragment;
  EXPECT_EQ(f.what, "scene.yaml:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": " + f.message);
  EXPECT_EQ(f.what.find('\n'), std::string::npos) << "not one line: " << f.what;
}

INSTANTIATE_TEST_SUITE_P(Scenes, BadSceneTest, ::testing::ValuesIn(bad_scenes()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BadScenes, TheCasesAreDistinct) {
  std::set<std::string> texts;
  for (const auto& c : bad_scenes()) EXPECT_TRUE(texts.insert(c.text).second) << c.name;
  EXPECT_GE(texts.size(), 12u);
}

TEST(BadScenes, EveryCaseIsOneEditAwayFromBeingTestedAgainstAValidScene) {
  // The camera block the cases start from is itself valid, so each error comes from the edit.
  EXPECT_NO_THROW(test::parse(kCamera));
}

}  // namespace
}  // namespace mvskel::sim::scene
