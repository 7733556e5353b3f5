// The streaming API's order and selection: captures arrive in capture-time order across cameras,
// each camera's frame indices increase, stamps lie inside the run, and the camera subset and the
// per-camera frame limit are respected.
#include <map>

#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/capture_schedule.hpp"
#include "mvskel/sim/sensor/camera_clock.hpp"
#include "sim_test_util.hpp"

namespace mvskel::sim::simulator {
namespace {

using test::TinyScene;

// Three free-running cameras with different phases, jitter and drops, so their captures interleave
// irregularly; no person (ordering does not depend on content and the run stays short).
TinyScene jittery_scene() {
  TinyScene s;
  s.duration_s = 0.4;
  s.seed = 7;
  s.people.clear();
  s.cameras =
      "  - name: C0\n"
      "    pose: {position: [-2.3, -2.3, 2.4], look_at: [0, 0, 1]}\n"
      "    clock: {offset_s: 0.011, jitter_s: 0.004, drop_probability: 0.2}\n"
      "  - name: C1\n"
      "    pose: {position: [2.3, -2.3, 2.4], look_at: [0, 0, 1]}\n"
      "    clock: {offset_s: 0.0, jitter_s: 0.004, drop_probability: 0.2, colour_depth_offset_s: 0.006}\n"
      "  - name: C2\n"
      "    pose: {position: [2.3, 2.3, 2.4], look_at: [0, 0, 1]}\n"
      "    clock: {offset_s: 0.023, rate_hz: 15, jitter_s: 0.002}\n";
  return s;
}

TEST(SimulatorSchedule, CapturesComeInCaptureTimeOrderAndMatchEachCamerasClock) {
  const scene::Scene scene = jittery_scene().parse();
  Simulator simulator(scene);
  const double duration = simulator.duration_s();

  std::map<int, std::vector<sensor::Capture>> expected;
  for (std::size_t i = 0; i < scene.cameras.size(); ++i)
    expected[static_cast<int>(i)] =
        sensor::CameraClock(scene.cameras[i].clock, scene.seed, static_cast<int>(i)).schedule(duration);

  std::map<int, std::vector<core::RgbdFrame>> seen;
  double last_stamp = -1.0;
  SimulatedCapture c;
  std::size_t n = 0;
  while (simulator.next(c)) {
    ++n;
    EXPECT_EQ(simulator.delivered(), n);
    const core::RgbdFrame& f = c.frame;
    EXPECT_GE(f.stamp_s, last_stamp) << "capture " << n << " of " << f.camera_name << " arrives out of order";
    last_stamp = f.stamp_s;
    EXPECT_GE(f.stamp_s, 0.0);
    EXPECT_LT(f.stamp_s, duration);
    EXPECT_GE(f.colour_stamp_s, 0.0);
    EXPECT_LT(f.colour_stamp_s, duration);
    ASSERT_GE(f.camera_index, 0);
    ASSERT_LT(f.camera_index, static_cast<int>(scene.cameras.size()));
    EXPECT_EQ(f.camera_name, scene.cameras[static_cast<std::size_t>(f.camera_index)].name);
    EXPECT_EQ(c.truth.camera_index, f.camera_index);
    EXPECT_EQ(c.truth.frame_index, f.frame_index);
    auto& mine = seen[f.camera_index];
    if (!mine.empty()) {
      EXPECT_GT(f.frame_index, mine.back().frame_index) << f.camera_name;
    }
    mine.push_back(f);
  }
  EXPECT_EQ(n, simulator.capture_count());
  EXPECT_FALSE(simulator.next(c)) << "next() after the end must stay false";

  // Nothing lost or invented: each camera delivered exactly its clock's schedule.
  bool some_drop = false;
  for (const auto& [camera, captures] : expected) {
    const auto& got = seen[camera];
    ASSERT_EQ(got.size(), captures.size()) << "camera " << camera;
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].frame_index, captures[k].frame_index);
      EXPECT_EQ(got[k].stamp_s, captures[k].stamp_s);
      EXPECT_EQ(got[k].colour_stamp_s, captures[k].colour_stamp_s);
      if (k > 0 && captures[k].frame_index > captures[k - 1].frame_index + 1) some_drop = true;
    }
  }
  EXPECT_TRUE(some_drop) << "the scene should exercise dropped frames";
}

TEST(SimulatorSchedule, CameraSubsetDeliversOnlyThoseCamerasWithTheScenesIndices) {
  const scene::Scene scene = jittery_scene().parse();
  SimulatorOptions options;
  options.cameras = {"C2", "C0"};
  options.max_frames_per_camera = 2;
  Simulator simulator(scene, options);
  EXPECT_EQ(simulator.capture_count(), 4u);

  std::map<int, std::vector<std::uint64_t>> frames;
  SimulatedCapture c;
  while (simulator.next(c)) {
    EXPECT_NE(c.frame.camera_name, "C1");
    EXPECT_EQ(c.frame.camera_name, scene.cameras[static_cast<std::size_t>(c.frame.camera_index)].name);
    frames[c.frame.camera_index].push_back(c.frame.frame_index);
  }
  ASSERT_EQ(frames.size(), 2u);
  // The limit keeps each camera's first captures (a prefix of its schedule).
  for (const int camera : {0, 2}) {
    const auto schedule = sensor::CameraClock(scene.cameras[static_cast<std::size_t>(camera)].clock, scene.seed, camera)
                              .schedule(simulator.duration_s());
    ASSERT_EQ(frames[camera].size(), 2u) << camera;
    EXPECT_EQ(frames[camera][0], schedule[0].frame_index);
    EXPECT_EQ(frames[camera][1], schedule[1].frame_index);
  }
}

TEST(SimulatorSchedule, FrameLimitAndDurationOverrideBoundTheRun) {
  const scene::Scene scene = jittery_scene().parse();
  SimulatorOptions zero;
  zero.max_frames_per_camera = 0;
  Simulator none(scene, zero);
  EXPECT_EQ(none.capture_count(), 0u);
  SimulatedCapture c;
  EXPECT_FALSE(none.next(c));

  SimulatorOptions shorter;
  shorter.duration_s = 0.1;
  Simulator brief(scene, shorter);
  EXPECT_EQ(brief.duration_s(), 0.1);
  EXPECT_LT(brief.capture_count(), Simulator(scene).capture_count());
  // Counting stops at the schedule; no rendering is needed to know it.
  std::size_t expected = 0;
  for (std::size_t i = 0; i < scene.cameras.size(); ++i)
    expected += sensor::CameraClock(scene.cameras[i].clock, scene.seed, static_cast<int>(i)).schedule(0.1).size();
  EXPECT_EQ(brief.capture_count(), expected);
}

// A run without a renderer (detections from the truth) steps through capture_schedule: the
// Simulator delivers exactly those captures, in that order, for a subset and a frame limit too.
TEST(SimulatorSchedule, DeliversExactlyTheCaptureScheduleOfTheCamerasUsed) {
  const scene::Scene scene = jittery_scene().parse();
  SimulatorOptions options;
  options.cameras = {"C2", "C1"};
  options.max_frames_per_camera = 3;
  Simulator simulator(scene, options);
  const std::vector<bool> used = cameras_used(scene, options.cameras);
  EXPECT_EQ(used, (std::vector<bool>{false, true, true}));
  EXPECT_EQ(cameras_used(scene, {}), (std::vector<bool>{true, true, true}));
  const std::vector<sensor::Capture> schedule = capture_schedule(scene, used, simulator.duration_s(), 3);
  ASSERT_EQ(schedule.size(), simulator.capture_count());
  SimulatedCapture c;
  for (const sensor::Capture& expected : schedule) {
    ASSERT_TRUE(simulator.next(c));
    EXPECT_EQ(c.frame.camera_index, expected.camera_index);
    EXPECT_EQ(c.frame.frame_index, expected.frame_index);
    EXPECT_EQ(c.frame.stamp_s, expected.stamp_s);
    EXPECT_EQ(c.frame.colour_stamp_s, expected.colour_stamp_s);
  }
  EXPECT_FALSE(simulator.next(c));
}

TEST(SimulatorSchedule, UnknownCameraNameIsAnInputErrorNamingIt) {
  const scene::Scene scene = jittery_scene().parse();
  SimulatorOptions options;
  options.cameras = {"C0", "Kitchen7"};
  try {
    Simulator simulator(scene, options);
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Kitchen7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cameras_used(scene, {"Kitchen7"}), core::InputError);
}

TEST(SimulatorSchedule, NonPositiveDurationIsAnInputError) {
  const scene::Scene scene = jittery_scene().parse();
  for (const double d : {0.0, -1.0}) {
    SimulatorOptions options;
    options.duration_s = d;
    EXPECT_THROW(Simulator(scene, options), core::InputError) << d;
  }
}

}  // namespace
}  // namespace mvskel::sim::simulator
