// A renderer in a process of its own: the same bytes as a Renderer here, the Renderer's errors
// passed back, and a worker that never outlives its RendererProcess nor hides its death.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "mvskel/sim/render/renderer_process.hpp"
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

void expect_same(const DepthView& a, const DepthView& b) {
  EXPECT_TRUE(same_bytes(a.depth_m, b.depth_m));
  EXPECT_TRUE(same_bytes(a.cos_incidence, b.cos_incidence));
  EXPECT_TRUE(same_bytes(a.albedo, b.albedo));
  EXPECT_TRUE(same_bytes(a.instance, b.instance));
  EXPECT_TRUE(same_bytes(a.part, b.part));
}

void expect_same(const ColourView& a, const ColourView& b) {
  EXPECT_TRUE(same_bytes(a.bgr, b.bgr));
  EXPECT_TRUE(same_bytes(a.depth_m, b.depth_m));
  EXPECT_TRUE(same_bytes(a.instance, b.instance));
  EXPECT_TRUE(same_bytes(a.part, b.part));
}

TEST(RendererProcess, DrawsTheSameBytesAsARendererInThisProcess) {
  const core::RigCamera cam = corner_camera();
  const auto room = build_room_meshes(furnished_room());
  TriangleMesh a = person_box({0.3, 0.2, 0.85}, {40, 90, 170}, core::BodyPart::Torso);
  const TriangleMesh b = person_box({-0.6, -0.4, 0.85}, {170, 60, 40}, core::BodyPart::Pelvis);
  const PersonMeshRef people[] = {{0, &a}, {1, &b}};
  Renderer here;
  RendererProcess there;
  EXPECT_EQ(there.context_description(), here.context_description());
  here.set_scene_meshes(room);
  there.set_scene_meshes(room);
  for (int step = 0; step < 3; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    // A person that moves between renders (only its positions change) and, at step 2, one whose
    // colours change (its static attributes are sent again).
    for (Eigen::Vector3f& p : a.positions_m) p.x() += 0.05f;
    if (step == 2)
      for (Rgb8& c : a.colours) c = {200, 200, 20};
    expect_same(here.render_depth(cam, people), there.render_depth(cam, people));
    expect_same(here.render_colour(cam, people), there.render_colour(cam, people));
  }
  // A larger camera than before grows the shared memory; the views are still the same.
  core::RigCamera full_hd = cam;
  full_hd.calib = core::kinect_v2_preset(core::ColourResolution::Full1080p);
  full_hd.T_world_colour = cam.T_world_colour;
  const ColourView big = there.render_colour(full_hd, people);
  EXPECT_EQ(big.bgr.cols, 1920);
  expect_same(here.render_colour(full_hd, people), big);
  EXPECT_GT(cv::countNonZero(big.instance == 1), 2000);
}

TEST(RendererProcess, ADepthViewSurvivesAColourRenderButNotTheNextDepthRender) {
  const core::RigCamera cam = corner_camera();
  TriangleMesh a = person_box({0.3, 0.2, 0.85}, {40, 90, 170}, core::BodyPart::Torso);
  const PersonMeshRef people[] = {{0, &a}};
  RendererProcess there;
  there.set_scene_meshes(build_room_meshes(furnished_room()));
  const DepthView depth = there.render_depth(cam, people);
  const cv::Mat kept = depth.depth_m.clone();
  there.render_colour(cam, people);
  EXPECT_TRUE(same_bytes(depth.depth_m, kept));  // each pass has its own shared memory
  for (Eigen::Vector3f& p : a.positions_m) p.x() -= 0.4f;
  const DepthView next = there.render_depth(cam, people);
  EXPECT_EQ(next.depth_m.data, depth.depth_m.data);  // the same memory, overwritten
  EXPECT_FALSE(same_bytes(next.depth_m, kept));
}

TEST(RendererProcess, PassesTheRenderersInputErrorsBackAndGoesOn) {
  RendererProcess r;
  test::expect_clear_errors_for_bad_input(r);
}

bool process_exists(pid_t pid) { return kill(pid, 0) == 0 || errno != ESRCH; }

TEST(RendererProcess, EndsItsWorkerWhenDestroyed) {
  pid_t pid = 0;
  {
    RendererProcess r;
    pid = r.pid();
    ASSERT_GT(pid, 0);
    EXPECT_TRUE(process_exists(pid));
  }
  // Reaped, not a zombie: the pid is gone and no longer our child.
  EXPECT_FALSE(process_exists(pid));
  EXPECT_EQ(waitpid(pid, nullptr, WNOHANG), -1);
}

TEST(RendererProcess, AWorkerThatDiedIsAnErrorNamingIt) {
  RendererProcess r;
  const pid_t pid = r.pid();
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  try {
    r.render_depth(corner_camera(), {});
    FAIL() << "rendering with a dead worker did not throw";
  } catch (const core::InputError& e) {
    FAIL() << "an InputError for a dead worker: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("pid " + std::to_string(pid)));
    EXPECT_THAT(e.what(), HasSubstr("killed by signal"));
  }
  // Every later call says the same, without waiting on any other process.
  try {
    r.render_colour(corner_camera(), {});
    FAIL() << "rendering with a dead worker did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("pid " + std::to_string(pid)));
    EXPECT_THAT(e.what(), HasSubstr("killed by signal"));
  }
}

TEST(RendererProcess, AMissingWorkerProgramNamesWhereItWasLookedFor) {
  const char* old = std::getenv("MVSKEL_RENDER_WORKER");
  const std::string saved = old ? old : "";
  setenv("MVSKEL_RENDER_WORKER", "/nonexistent/mvskel-render-worker", 1);
  try {
    RendererProcess r;
    ADD_FAILURE() << "started a worker that does not exist";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("MVSKEL_RENDER_WORKER = /nonexistent/mvskel-render-worker"));
  }
  if (old) setenv("MVSKEL_RENDER_WORKER", saved.c_str(), 1);
  else unsetenv("MVSKEL_RENDER_WORKER");
  EXPECT_EQ(render_worker_path().filename(), "mvskel-render-worker");
}

}  // namespace
}  // namespace mvskel::sim::render
