// Two people, one standing between the camera and the other: the back person's joints behind the
// front person are OccludedByOther and lie on the front person's instance mask, the front person's
// joints are visible on their own mask, and moving the front person aside uncovers the back one.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "sim_test_util.hpp"

namespace mvskel::sim::simulator {
namespace {

constexpr int kBack = 0, kFront = 1;  // person ids (their order in the scene)

// One low camera at the room's -x wall looking along +x at chest height, small images (a Kinect
// v2 lens scaled down: colour 320x180, depth 128x106) so that a frame renders quickly; the ideal
// sensor, since only the label images matter here. Both people face the camera (heading -90 deg
// turns the clip's forward, world -y at heading 0, towards -x) and perform in place.
SimulatedCapture first_capture(const Eigen::Vector2d& front_xy_m) {
  test::TinyScene s;
  s.duration_s = 0.6;
  s.defaults =
      "  model:\n"
      "    colour: {width_px: 320, height_px: 180, fx_px: 180.23, fy_px: 180.23, cx_px: 159.5, cy_px: 89.5}\n"
      "    depth: {width_px: 128, height_px: 106, fx_px: 91.36, fy_px: 91.36, cx_px: 63.5, cy_px: 52.5}\n"
      "  sensor: ideal\n";
  s.cameras =
      "  - name: C0\n"
      "    pose: {position: [-2.3, 0, 1.3], look_at: [2.0, 0, 1.1]}\n"
      "    clock: {offset_s: 0.5}\n";  // clear of the clip's first frame (a reference pose)
  const auto person = [](const std::string& name, double x, double y) {
    return "  - name: " + name +
           "\n"
           "    motion: {clip: \"assimp:BVH/01_03.bvh\", rig_map: rigs/cmu_bvh.yaml}\n"
           "    placement: {xy_m: [" +
           std::to_string(x) + ", " + std::to_string(y) +
           "], heading_deg: -90, keep_root_translation: false}\n";
  };
  s.people = person("back", 1.2, 0.0) + person("front", front_xy_m.x(), front_xy_m.y());
  SimulatorOptions o;
  o.max_frames_per_camera = 1;
  Simulator simulator(s.parse(), o);
  SimulatedCapture c;
  EXPECT_TRUE(simulator.next(c));
  EXPECT_EQ(c.truth.people.size(), 2u);
  return c;
}

std::uint16_t instance_at(const core::FrameTruth& t, const Eigen::Vector2d& uv) {
  return t.instance_colour.at<std::uint16_t>(static_cast<int>(std::floor(uv.y())), static_cast<int>(std::floor(uv.x())));
}

std::uint16_t instance_of(int person_id) { return static_cast<std::uint16_t>(person_id + 1); }

const core::PersonView& person(const core::FrameTruth& t, int id) {
  for (const core::PersonView& pv : t.people)
    if (pv.person_id == id) return pv;
  throw std::out_of_range("no person " + std::to_string(id));
}

// Visible joints lie on their own person's mask; a joint on another person's mask is OccludedByOther.
void expect_labels_agree(const core::FrameTruth& t) {
  for (const core::PersonView& pv : t.people)
    for (int j = 0; j < core::kNumJoints; ++j) {
      if (pv.visibility[j] == core::Visibility::OutOfView) continue;
      const std::uint16_t seen = instance_at(t, pv.uv_colour_px[j]);
      const std::string what =
          std::string(core::joint_name(static_cast<core::Joint>(j))) + " of person " + std::to_string(pv.person_id);
      if (pv.visibility[j] == core::Visibility::Visible) {
        EXPECT_EQ(seen, instance_of(pv.person_id)) << what;
      }
      if (seen != 0 && seen != instance_of(pv.person_id)) {
        EXPECT_EQ(pv.visibility[j], core::Visibility::OccludedByOther) << what;
      }
    }
}

TEST(SimulatorOcclusion, PersonInFrontHidesTheOneBehind) {
  const SimulatedCapture occluded = first_capture({-0.8, 0.0});  // on the line camera -> back person
  const core::FrameTruth& t = occluded.truth;
  expect_labels_agree(t);

  const core::PersonView& back = person(t, kBack);
  const core::PersonView& front = person(t, kFront);
  int back_in_view = 0, back_behind_front = 0, front_in_view = 0, front_visible = 0;
  for (int j = 0; j < core::kNumJoints; ++j) {
    if (back.visibility[j] != core::Visibility::OutOfView) {
      ++back_in_view;
      if (instance_at(t, back.uv_colour_px[j]) == instance_of(kFront)) {
        ++back_behind_front;
        EXPECT_EQ(back.visibility[j], core::Visibility::OccludedByOther)
            << core::joint_name(static_cast<core::Joint>(j));
      }
    }
    if (front.visibility[j] != core::Visibility::OutOfView) {
      ++front_in_view;
      if (front.visibility[j] == core::Visibility::Visible) ++front_visible;
      EXPECT_NE(front.visibility[j], core::Visibility::OccludedByOther)
          << "front person's " << core::joint_name(static_cast<core::Joint>(j));
      EXPECT_NE(instance_at(t, front.uv_colour_px[j]), instance_of(kBack))
          << "front person's " << core::joint_name(static_cast<core::Joint>(j)) << " on the back person's mask";
    }
  }
  std::printf("back: %d joints in view, %d behind the front person (mask %d px); front: %d in view, %d visible\n",
              back_in_view, back_behind_front, back.mask_area_px, front_in_view, front_visible);
  EXPECT_EQ(back_in_view, core::kNumJoints);
  EXPECT_GE(back_behind_front, core::kNumJoints * 2 / 3) << "the front person should cover most of the back one";
  EXPECT_GE(front_in_view, core::kNumJoints / 2);
  EXPECT_GE(front_visible, front_in_view * 2 / 3);

  // The front person steps 1.8 m aside (out of the camera's view): the same back pose, uncovered.
  const SimulatedCapture aside = first_capture({-0.8, 1.8});
  const core::FrameTruth& u = aside.truth;
  expect_labels_agree(u);
  const core::PersonView& back_alone = person(u, kBack);
  int uncovered = 0, still_occluded = 0;
  for (int j = 0; j < core::kNumJoints; ++j) {
    EXPECT_EQ(back_alone.p_world_m[j], back.p_world_m[j]);
    if (back_alone.visibility[j] != core::Visibility::OutOfView) {
      EXPECT_NE(instance_at(u, back_alone.uv_colour_px[j]), instance_of(kFront));
    }
    if (back.visibility[j] != core::Visibility::OccludedByOther) continue;
    if (back_alone.visibility[j] == core::Visibility::OccludedByOther) {
      ++still_occluded;
    } else {
      ++uncovered;
    }
  }
  std::printf("front person aside: %d of the back person's occluded joints uncovered, %d not (mask %d px)\n", uncovered,
              still_occluded, back_alone.mask_area_px);
  EXPECT_GE(uncovered, core::kNumJoints * 2 / 3);
  EXPECT_GT(back_alone.mask_area_px, 2 * back.mask_area_px);
}

}  // namespace
}  // namespace mvskel::sim::simulator
