#pragma once
// What the renderer tests share: a small scene drawn from several renderers (a Kinect v2 in a
// corner of a furnished room, people as boxes), the text of an error, and the bad-input cases
// every renderer must reject alike. Images are compared with sim/image_bytes.hpp.
#include <cmath>
#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "mvskel/sim/scene/scene.hpp"
#include "sim/image_bytes.hpp"
#include "test_meshes.hpp"

namespace mvskel::sim::render::test {

using sim::test::same_bytes;

inline core::RigCamera corner_camera() {
  core::RigCamera cam;
  cam.name = "kinect_a";
  cam.calib = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  cam.T_world_colour = core::look_at({2.6, 2.6, 2.2}, {-0.3, -0.3, 0.0});
  return cam;
}

inline scene::Room furnished_room() {
  scene::Room room;
  room.furniture.push_back({{-1.5, 1.0}, {0.8, 0.5, 0.75}, 20.0, {120, 100, 80}});
  return room;
}

inline TriangleMesh person_box(const Eigen::Vector3d& centre, Rgb8 colour, core::BodyPart part) {
  TriangleMesh mesh;
  TestBox box;
  box.centre_m = centre;
  box.half_m = {0.2, 0.15, 0.85};
  box.colour = colour;
  box.part = part;
  add_box(mesh, box);
  return mesh;
}

// What f() throws as an InputError, or "no InputError".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// Runs the Renderer's bad-input cases on `r` (a Renderer, or a RendererProcess, which must pass
// the same errors back) and checks each message, then that `r` still renders. R's constructor
// with bad options must fail the same way.
template <class R>
void expect_clear_errors_for_bad_input(R& r) {
  using ::testing::HasSubstr;
  core::RigCamera cam = corner_camera();
  cam.calib.depth.width_px = 0;
  EXPECT_THAT(error_of([&] { r.render_depth(cam, {}); }), HasSubstr("camera 'kinect_a': depth camera: image size 0x424"));
  cam = corner_camera();
  cam.calib.colour.fx_px = 0;
  EXPECT_THAT(error_of([&] { r.render_colour(cam, {}); }), HasSubstr("focal lengths"));

  cam = corner_camera();
  TriangleMesh person = person_box({0, 0, 0.85}, {1, 2, 3}, core::BodyPart::Torso);
  TriangleMesh broken = person;
  broken.normals.pop_back();
  EXPECT_THAT(error_of([&] { const PersonMeshRef p[] = {{2, &broken}}; r.render_depth(cam, p); }),
              HasSubstr("person 2 mesh: normals has 23 entries but positions_m has 24"));
  broken = person;
  broken.indices[5] = 24;
  EXPECT_THAT(error_of([&] { const PersonMeshRef p[] = {{2, &broken}}; r.render_depth(cam, p); }),
              HasSubstr("indices[5] = 24 is out of range"));
  EXPECT_THAT(error_of([&] { const PersonMeshRef p[] = {{-1, &person}}; r.render_depth(cam, p); }),
              HasSubstr("person id -1"));
  EXPECT_THAT(error_of([&] { const PersonMeshRef p[] = {{70000, &person}}; r.render_colour(cam, p); }),
              HasSubstr("person id 70000"));
  EXPECT_THAT(error_of([&] { const PersonMeshRef p[] = {{4, &person}, {4, &person}}; r.render_depth(cam, p); }),
              HasSubstr("appears twice"));
  EXPECT_THAT(error_of([&] { const PersonMeshRef p[] = {{4, nullptr}}; r.render_depth(cam, p); }),
              HasSubstr("no mesh"));
  broken = person;
  broken.indices.pop_back();
  EXPECT_THAT(error_of([&] { r.set_scene_meshes({&broken, 1}); }), HasSubstr("scene mesh 0 mesh: indices has 35"));
  EXPECT_THAT(error_of([] { R bad(RendererOptions{.near_m = 0.0}); }), HasSubstr("near_m"));
  core::Isometry3 nan_pose = core::Isometry3::Identity();
  nan_pose.translation().x() = std::nan("");
  EXPECT_THAT(error_of([&] { DepthView v; r.render_depth(cam.calib.depth, nan_pose, {}, v); }), HasSubstr("not finite"));
  // A lens whose model folds over inside the image cannot be rendered.
  core::PinholeCamera folded = core::kinect_v2_preset().depth;
  folded.distortion = {-2.0, 0, 0, 0, 0};
  EXPECT_THAT(error_of([&] { DepthView v; r.render_depth(folded, core::Isometry3::Identity(), {}, v); }),
              HasSubstr("cannot be inverted"));
  // After the errors the renderer still works.
  const PersonMeshRef ok[] = {{2, &person}};
  EXPECT_GT(cv::countNonZero(r.render_depth(cam, ok).instance == 3), 1000);
}

}  // namespace mvskel::sim::render::test
