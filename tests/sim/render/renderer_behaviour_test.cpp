// The renderer's behaviour around the pixels: determinism, several contexts, empty input,
// changed meshes, and clear errors for bad input.
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "mvskel/sim/render/room_meshes.hpp"
#include "render_test_scene.hpp"

namespace mvskel::sim::render {
namespace {

using ::testing::HasSubstr;
using test::corner_camera;
using test::error_of;
using test::furnished_room;
using test::same_bytes;
using test::person_box;

TEST(Renderer, RendersAreByteIdenticalAcrossCallsAndContexts) {
  const core::RigCamera cam = corner_camera();
  const auto room = build_room_meshes(furnished_room());
  const TriangleMesh a = person_box({0.3, 0.2, 0.85}, {40, 90, 170}, core::BodyPart::Torso);
  const TriangleMesh b = person_box({-0.6, -0.4, 0.85}, {170, 60, 40}, core::BodyPart::Pelvis);
  const PersonMeshRef people[] = {{0, &a}, {1, &b}};
  Renderer first;
  first.set_scene_meshes(room);
  const ColourView c1 = first.render_colour(cam, people);
  const DepthView d1 = first.render_depth(cam, people);
  const ColourView c2 = first.render_colour(cam, people);
  const DepthView d2 = first.render_depth(cam, people);
  EXPECT_TRUE(same_bytes(c1.bgr, c2.bgr));
  EXPECT_TRUE(same_bytes(c1.depth_m, c2.depth_m));
  EXPECT_TRUE(same_bytes(d1.depth_m, d2.depth_m));
  EXPECT_TRUE(same_bytes(d1.instance, d2.instance));
  // A second context, alive at the same time, draws the same bytes.
  Renderer second;
  second.set_scene_meshes(room);
  const ColourView c3 = second.render_colour(cam, people);
  const DepthView d3 = second.render_depth(cam, people);
  EXPECT_TRUE(same_bytes(c1.bgr, c3.bgr));
  EXPECT_TRUE(same_bytes(c1.instance, c3.instance));
  EXPECT_TRUE(same_bytes(d1.depth_m, d3.depth_m));
  EXPECT_TRUE(same_bytes(d1.cos_incidence, d3.cos_incidence));
  EXPECT_TRUE(same_bytes(d1.albedo, d3.albedo));
  EXPECT_TRUE(same_bytes(d1.part, d3.part));
  // Interleaving the two contexts changes nothing either.
  EXPECT_TRUE(same_bytes(first.render_colour(cam, people).bgr, c1.bgr));
  // The image is not trivially constant: people, furniture, floor tiles and walls differ.
  cv::Scalar mean, stddev;
  cv::meanStdDev(c1.bgr, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0);
  EXPECT_GT(cv::countNonZero(c1.instance == 1), 2000);
  EXPECT_GT(cv::countNonZero(c1.instance == 2), 2000);
}

// Mesa's EGL surfaceless platform runs the same llvmpipe as OSMesa: every view, depth and colour,
// comes out byte-identical (the GL calls, shaders and rasteriser are the same; only how the
// context is made differs). CI has no GPU, so the EGL device platform is checked only where
// there is one.
TEST(Renderer, EglSurfacelessDrawsTheSameBytesAsOsMesa) {
  const core::RigCamera cam = corner_camera();
  const auto room = build_room_meshes(furnished_room());
  const TriangleMesh a = person_box({0.3, 0.2, 0.85}, {40, 90, 170}, core::BodyPart::Torso);
  const PersonMeshRef people[] = {{0, &a}};
  Renderer osmesa(RendererOptions{}, create_osmesa_context());
  Renderer egl(RendererOptions{}, create_egl_context(EglPlatform::Surfaceless));
  EXPECT_THAT(osmesa.context_description(), HasSubstr("OSMesa: llvmpipe"));
  EXPECT_THAT(egl.context_description(), HasSubstr("EGL surfaceless: llvmpipe"));
  osmesa.set_scene_meshes(room);
  egl.set_scene_meshes(room);
  const DepthView d1 = osmesa.render_depth(cam, people), d2 = egl.render_depth(cam, people);
  EXPECT_TRUE(same_bytes(d1.depth_m, d2.depth_m));
  EXPECT_TRUE(same_bytes(d1.cos_incidence, d2.cos_incidence));
  EXPECT_TRUE(same_bytes(d1.albedo, d2.albedo));
  EXPECT_TRUE(same_bytes(d1.instance, d2.instance));
  EXPECT_TRUE(same_bytes(d1.part, d2.part));
  const ColourView c1 = osmesa.render_colour(cam, people), c2 = egl.render_colour(cam, people);
  EXPECT_TRUE(same_bytes(c1.bgr, c2.bgr));
  EXPECT_TRUE(same_bytes(c1.depth_m, c2.depth_m));
  EXPECT_TRUE(same_bytes(c1.instance, c2.instance));
  EXPECT_GT(cv::countNonZero(d1.instance == 1), 1000);
  if (egl_device_available()) {
    Renderer device(RendererOptions{}, create_egl_context(EglPlatform::Device));
    device.set_scene_meshes(room);
    EXPECT_THAT(device.context_description(), HasSubstr("EGL device"));
    EXPECT_EQ(device.render_depth(cam, people).depth_m.size(), d1.depth_m.size());
  } else {
    EXPECT_THROW(create_egl_context(EglPlatform::Device), std::runtime_error);
  }
  EXPECT_EQ(parse_gl_api("egl", "--gl"), GlApi::Egl);
  EXPECT_EQ(parse_gl_api("auto", "--gl"), GlApi::Auto);
  EXPECT_THROW(parse_gl_api("vulkan", "--gl"), core::InputError);
}

TEST(Renderer, AContextCanBeCreatedAgainAfterOneIsDestroyed) {
  const core::RigCamera cam = corner_camera();
  const auto room = build_room_meshes(scene::Room{});
  cv::Mat depth;
  {
    Renderer r;
    r.set_scene_meshes(room);
    depth = r.render_depth(cam, {}).depth_m;
  }
  Renderer again;
  again.set_scene_meshes(room);
  EXPECT_TRUE(same_bytes(again.render_depth(cam, {}).depth_m, depth));
  EXPECT_THAT(again.context_description(), HasSubstr("OpenGL"));
}

TEST(Renderer, ZeroPeopleRenderTheRoomWithEmptyLabels) {
  Renderer r;
  r.set_scene_meshes(build_room_meshes(furnished_room()));
  const DepthView d = r.render_depth(corner_camera(), {});
  const ColourView c = r.render_colour(corner_camera(), {});
  EXPECT_EQ(cv::countNonZero(d.instance), 0);
  EXPECT_EQ(cv::countNonZero(d.part), 0);
  EXPECT_EQ(cv::countNonZero(c.instance), 0);
  // Looking down from a corner into a closed room, every depth pixel sees floor, wall or furniture.
  EXPECT_EQ(cv::countNonZero(d.depth_m > 0), d.depth_m.rows * d.depth_m.cols);
  EXPECT_EQ(cv::countNonZero(c.depth_m > 0), c.depth_m.rows * c.depth_m.cols);
  double z_min, z_max;
  cv::minMaxLoc(d.depth_m, &z_min, &z_max);
  EXPECT_GT(z_min, 0.5);
  EXPECT_LT(z_max, 9.0);  // the far corner of a 6 m room is ~8.2 m away
  // No scene at all: nothing is hit.
  Renderer empty;
  EXPECT_EQ(cv::countNonZero(empty.render_depth(corner_camera(), {}).depth_m), 0);
}

TEST(Renderer, ChangedColoursAndPartsOfAPersonAreReuploaded) {
  Renderer r;
  const core::RigCamera cam = corner_camera();
  TriangleMesh person = person_box({0.0, 0.0, 0.85}, {255, 255, 255}, core::BodyPart::Torso);
  const PersonMeshRef people[] = {{7, &person}};
  DepthView before = r.render_depth(cam, people);
  const cv::Mat mask = before.instance == 8;
  ASSERT_GT(cv::countNonZero(mask), 1000);
  EXPECT_NEAR(cv::mean(before.albedo, mask)[0], 1.0, 1e-4);
  EXPECT_EQ(cv::mean(before.part, mask)[0], static_cast<double>(core::BodyPart::Torso));
  for (auto& c : person.colours) c = {0, 0, 0};
  for (auto& p : person.parts) p = core::BodyPart::Head;
  // Moving it too: positions are uploaded every call.
  for (auto& p : person.positions_m) p.x() += 0.5f;
  DepthView after = r.render_depth(cam, people);
  const cv::Mat mask_after = after.instance == 8;
  ASSERT_GT(cv::countNonZero(mask_after), 1000);
  EXPECT_FALSE(same_bytes(mask, mask_after));
  EXPECT_NEAR(cv::mean(after.albedo, mask_after)[0], 0.0, 1e-4);
  EXPECT_EQ(cv::mean(after.part, mask_after)[0], static_cast<double>(core::BodyPart::Head));
}

TEST(Renderer, ColourIsBgrAndTheBackgroundIsTheOptionsColour) {
  Renderer r(RendererOptions{.background = {10, 20, 30}});
  const core::RigCamera cam = corner_camera();
  const TriangleMesh red = person_box({0.0, 0.0, 0.85}, {230, 20, 20}, core::BodyPart::Torso);
  const PersonMeshRef people[] = {{0, &red}};
  const ColourView c = r.render_colour(cam, people);
  const cv::Mat person = c.instance == 1;
  ASSERT_GT(cv::countNonZero(person), 1000);
  const cv::Scalar mean = cv::mean(c.bgr, person);
  EXPECT_GT(mean[2], 3 * mean[0]);  // red lands in OpenCV's third channel
  EXPECT_GT(mean[2], 3 * mean[1]);
  const cv::Mat nothing = c.depth_m == 0;
  ASSERT_GT(cv::countNonZero(nothing), 100000);
  const cv::Scalar background = cv::mean(c.bgr, nothing);
  EXPECT_EQ(background, cv::Scalar(30, 20, 10, 0));
}

TEST(Renderer, OutputBuffersAreReusedWhenTheSizeMatches) {
  Renderer r;
  r.set_scene_meshes(build_room_meshes(scene::Room{}));
  const core::RigCamera cam = corner_camera();
  DepthView view;
  r.render_depth(cam.calib.depth, cam.T_world_depth(), {}, view);
  const void* data = view.depth_m.data;
  r.render_depth(cam.calib.depth, cam.T_world_depth(), {}, view);
  EXPECT_EQ(view.depth_m.data, data);
}

TEST(Renderer, BadInputGivesAClearError) {
  Renderer r;
  test::expect_clear_errors_for_bad_input(r);
}

}  // namespace
}  // namespace mvskel::sim::render
