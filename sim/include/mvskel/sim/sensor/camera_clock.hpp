#pragma once
// Per-camera capture clocks: when each Kinect captures depth and colour. Kinect v2 units run
// free at 30 Hz, are not synchronised with each other, and trigger colour and depth separately
// (libfreenect2 #721); the clock models rate, phase offset, jitter, drops and the colour-depth
// offset. Times are seconds on the scene clock (from scene start), never wall-clock.
#include <cstdint>
#include <optional>
#include <vector>

#include "mvskel/sim/sensor/sensor_params.hpp"

namespace mvskel::sim::sensor {

struct Capture {
  int camera_index = 0;
  std::uint64_t frame_index = 0;  // k of the nominal capture k / rate + offset (drops consume it)
  double stamp_s = 0.0;           // depth capture time
  double colour_stamp_s = 0.0;    // stamp_s + colour_depth_offset_s
};

class CameraClock {
 public:
  // Throws InputError when rate_hz <= 0, jitter_s < 0, drop_probability outside [0, 1], or the
  // jitter is so large (3 jitter_s >= half a period) that one camera's captures could reorder.
  CameraClock(const CameraClockParams& params, std::uint64_t scene_seed, int camera_index);

  // Capture k, computed alone (seeded by Rng::stream(scene_seed, camera_index, k, <clock tag>)):
  // depth stamp k / rate + offset + jitter, jitter ~ N(0, jitter_s) truncated at 3 sigma;
  // nullopt when the frame is dropped (Bernoulli(drop_probability)) or when its depth or colour
  // stamp falls outside [0, duration_s).
  std::optional<Capture> capture(std::uint64_t frame_index, double duration_s) const;

  // Every capture in [0, duration_s), in frame-index (= time) order. The schedule of a shorter
  // duration is a prefix of a longer one's.
  std::vector<Capture> schedule(double duration_s) const;

  const CameraClockParams& params() const { return params_; }
  int camera_index() const { return camera_index_; }

 private:
  CameraClockParams params_;
  std::uint64_t scene_seed_;
  int camera_index_;
};

// All cameras' captures in capture-time order (depth stamp; ties broken by camera index, then
// frame index): the order in which a real network's frames would arrive.
std::vector<Capture> merge_schedules(const std::vector<std::vector<Capture>>& per_camera);

// Convenience: the merged schedule of one clock per camera (clocks[i] must have camera index i).
std::vector<Capture> merged_schedule(const std::vector<CameraClock>& clocks, double duration_s);

}  // namespace mvskel::sim::sensor
