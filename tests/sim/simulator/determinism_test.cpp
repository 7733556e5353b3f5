// Same scene + seed => byte-identical captures; another seed changes the noise and nothing else.
#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "sim_test_util.hpp"

namespace mvskel::sim::simulator {
namespace {

using test::same_bytes;

SimulatorOptions three_frames() {
  SimulatorOptions o;
  o.max_frames_per_camera = 3;
  return o;
}

void expect_same_truth(const core::FrameTruth& a, const core::FrameTruth& b) {
  EXPECT_EQ(a.stamp_s, b.stamp_s);
  ASSERT_EQ(a.people.size(), b.people.size());
  for (std::size_t p = 0; p < a.people.size(); ++p) {
    EXPECT_EQ(a.people[p].person_id, b.people[p].person_id);
    EXPECT_EQ(a.people[p].mask_area_px, b.people[p].mask_area_px);
    for (int j = 0; j < core::kNumJoints; ++j) {
      EXPECT_EQ(a.people[p].p_world_m[j], b.people[p].p_world_m[j]);
      EXPECT_EQ(a.people[p].uv_colour_px[j], b.people[p].uv_colour_px[j]);
      EXPECT_EQ(a.people[p].uv_depth_px[j], b.people[p].uv_depth_px[j]);
      EXPECT_EQ(a.people[p].visibility[j], b.people[p].visibility[j]);
    }
  }
}

void expect_same_capture(const SimulatedCapture& a, const SimulatedCapture& b) {
  EXPECT_EQ(a.frame.camera_index, b.frame.camera_index);
  EXPECT_EQ(a.frame.frame_index, b.frame.frame_index);
  EXPECT_EQ(a.frame.stamp_s, b.frame.stamp_s);
  EXPECT_EQ(a.frame.colour_stamp_s, b.frame.colour_stamp_s);
  ASSERT_FALSE(a.frame.colour_bgr.empty());
  ASSERT_FALSE(a.frame.depth_m.empty());
  ASSERT_FALSE(a.frame.registered_depth_m.empty());
  EXPECT_TRUE(same_bytes(a.frame.colour_bgr, b.frame.colour_bgr));
  EXPECT_TRUE(same_bytes(a.frame.depth_m, b.frame.depth_m));
  EXPECT_TRUE(same_bytes(a.frame.registered_depth_m, b.frame.registered_depth_m));
  EXPECT_TRUE(same_bytes(a.truth.instance_colour, b.truth.instance_colour));
  EXPECT_TRUE(same_bytes(a.truth.part_colour, b.truth.part_colour));
  EXPECT_TRUE(same_bytes(a.depth_instance, b.depth_instance));
  EXPECT_TRUE(same_bytes(a.depth_part, b.depth_part));
  expect_same_truth(a.truth, b.truth);
}

// Runs the scene with `options` and expects `reference`'s captures, in order, byte for byte.
void expect_run_gives(const scene::Scene& scene, const SimulatorOptions& options,
                      const std::vector<SimulatedCapture>& reference, const std::string& what) {
  const auto run = test::run_all(scene, options);
  ASSERT_EQ(run.size(), reference.size()) << what;
  for (std::size_t i = 0; i < run.size(); ++i) {
    SCOPED_TRACE(what + ", capture " + std::to_string(i));
    expect_same_capture(reference[i], run[i]);
  }
}

TEST(SimulatorDeterminism, SameSceneAndSeedGiveByteIdenticalCaptures) {
  const scene::Scene scene = test::TinyScene{}.parse();
  const auto first = test::run_all(scene, three_frames());
  ASSERT_EQ(first.size(), 6u);
  expect_run_gives(scene, three_frames(), first, "second run");
}

// Worker threads compute captures ahead, each with its own GL context: the captures, and their
// order, are those of one thread, byte for byte.
TEST(SimulatorDeterminism, ThreadCountDoesNotChangeAByte) {
  const scene::Scene scene = test::TinyScene{}.parse();
  SimulatorOptions one = three_frames();
  one.threads = 1;
  const auto reference = test::run_all(scene, one);
  ASSERT_EQ(reference.size(), 6u);
  for (int threads : {2, 3}) {
    SimulatorOptions o = three_frames();
    o.threads = threads;
    o.renderer_processes = RendererProcesses::Never;
    const Simulator probe(scene, o);
    EXPECT_EQ(probe.threads(), threads);
    EXPECT_EQ(probe.renderer_processes(), 0);
    expect_run_gives(scene, o, reference, "threads " + std::to_string(threads));
  }
}

// Renderers in processes of their own (one per worker) draw the same bytes as renderers here,
// for one worker and for several; Auto gives 2+ workers on llvmpipe their processes when it can.
TEST(SimulatorDeterminism, RendererProcessesDoNotChangeAByte) {
  const scene::Scene scene = test::TinyScene{}.parse();
  SimulatorOptions one = three_frames();
  one.threads = 1;
  one.renderer_processes = RendererProcesses::Never;
  const auto reference = test::run_all(scene, one);
  ASSERT_EQ(reference.size(), 6u);
  for (int threads : {1, 2}) {
    SimulatorOptions o = three_frames();
    o.threads = threads;
    o.renderer_processes = RendererProcesses::Always;
    const Simulator probe(scene, o);
    EXPECT_EQ(probe.renderer_processes(), threads);
    expect_run_gives(scene, o, reference, "threads " + std::to_string(threads) + " in renderer processes");
  }
  SimulatorOptions automatic = three_frames();
  automatic.threads = 2;
  automatic.gl = render::GlApi::OsMesa;
  EXPECT_EQ(Simulator(scene, automatic).renderer_processes(), 2);
  automatic.threads = 1;
  EXPECT_EQ(Simulator(scene, automatic).renderer_processes(), 0);
  // Without the worker program, auto keeps the renderers here and says why; always fails.
  setenv("MVSKEL_RENDER_WORKER", "/nonexistent/mvskel-render-worker", 1);
  automatic.threads = 2;
  const Simulator without(scene, automatic);
  EXPECT_EQ(without.renderer_processes(), 0);
  EXPECT_NE(without.renderer_description().find("no renderer processes: MVSKEL_RENDER_WORKER"), std::string::npos)
      << without.renderer_description();
  SimulatorOptions always = automatic;
  always.renderer_processes = RendererProcesses::Always;
  EXPECT_THROW(Simulator(scene, always), core::InputError);
  unsetenv("MVSKEL_RENDER_WORKER");
  EXPECT_EQ(parse_renderer_processes("always", "--renderer-processes"), RendererProcesses::Always);
  EXPECT_THROW(parse_renderer_processes("sometimes", "--renderer-processes"), core::InputError);
}

// Two simulators alive at once (two GL contexts) and stepped in turn still agree: no state leaks
// between instances through the renderer or the sensor model.
TEST(SimulatorDeterminism, InterleavedSimulatorsAgree) {
  const scene::Scene scene = test::TinyScene{}.parse();
  SimulatorOptions o;
  o.max_frames_per_camera = 2;
  Simulator a(scene, o);
  Simulator b(scene, o);
  SimulatedCapture ca, cb;
  // b runs one capture ahead of a, so each renders a different pose between the other's calls.
  ASSERT_TRUE(b.next(cb));
  std::vector<SimulatedCapture> from_b{cb};
  std::size_t compared = 0;
  while (a.next(ca)) {
    if (b.next(cb)) from_b.push_back(cb);
    ASSERT_LT(compared, from_b.size());
    const SimulatedCapture& other = from_b[compared++];
    EXPECT_TRUE(same_bytes(ca.frame.depth_m, other.frame.depth_m)) << compared;
    EXPECT_TRUE(same_bytes(ca.frame.colour_bgr, other.frame.colour_bgr)) << compared;
    EXPECT_TRUE(same_bytes(ca.truth.instance_colour, other.truth.instance_colour)) << compared;
  }
  EXPECT_EQ(compared, 4u);
}

TEST(SimulatorDeterminism, AnotherSeedChangesTheDepthNoiseButNotTheScene) {
  test::TinyScene s;
  const scene::Scene scene1 = s.parse();
  s.seed = 2;
  const scene::Scene scene2 = s.parse();
  SimulatorOptions o;
  o.max_frames_per_camera = 1;
  const auto a = test::run_all(scene1, o);
  const auto b = test::run_all(scene2, o);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("capture " + std::to_string(i));
    // The kinect_v2 preset perturbs most valid pixels (axial noise, quantised to 1 mm).
    const int changed = test::differing_pixels(a[i].frame.depth_m, b[i].frame.depth_m);
    EXPECT_GT(changed, a[i].frame.depth_m.rows * a[i].frame.depth_m.cols / 10);
    EXPECT_FALSE(same_bytes(a[i].frame.colour_bgr, b[i].frame.colour_bgr));
    // Geometry and truth come from the true rig and the clips, which the seed does not touch
    // (no jitter, drops or calibration error in this scene).
    EXPECT_EQ(a[i].frame.stamp_s, b[i].frame.stamp_s);
    EXPECT_TRUE(same_bytes(a[i].truth.instance_colour, b[i].truth.instance_colour));
    EXPECT_TRUE(same_bytes(a[i].depth_instance, b[i].depth_instance));
    expect_same_truth(a[i].truth, b[i].truth);
  }
}

}  // namespace
}  // namespace mvskel::sim::simulator
