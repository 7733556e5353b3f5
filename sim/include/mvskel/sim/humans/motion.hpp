#pragma once
// Motion clips: the animation of a BVH / FBX / glTF / Collada file, read with assimp and sampled
// by time (clips run at different rates: the CMU BVH files at 120 Hz, Boxing_Toes at 100 Hz).
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/humans/person.hpp"
#include "mvskel/sim/humans/skeleton.hpp"

namespace mvskel::sim::humans {

// Keys of one animated bone. Times are clip seconds. A bone without a track keeps its rest
// transform; a track with no keys of one kind keeps the rest value of that kind.
struct BoneTrack {
  int bone = -1;
  std::vector<double> position_t_s;
  std::vector<Eigen::Vector3d> position;   // clip units, in the parent's frame
  std::vector<double> rotation_t_s;
  std::vector<Eigen::Quaterniond> rotation;
  std::vector<double> scale_t_s;
  std::vector<Eigen::Vector3d> scale;
};

struct MotionClip {
  std::filesystem::path file;
  std::string name;            // the animation's name in the file
  Skeleton skeleton;
  std::vector<BoneTrack> tracks;
  double duration_s = 0.0;     // last key time (clip starts at 0)
  double key_rate_hz = 0.0;    // the file's ticks per second (informative: sampling is by time)
};

// Reads the first animation of `file`. A missing file, a file assimp cannot read or one without
// animation is an InputError at `where` (the scene's person entry) naming the file.
MotionClip load_motion_clip(const std::filesystem::path& file, const core::SourceMark& where = {});

// Clip time for scene time t: time_offset_s + speed * t, wrapped into [0, duration) when looping,
// clamped to [0, duration] otherwise.
// Drops the clip's first `frames` frames (keys before frames / key_rate_hz) and shifts the rest
// so that the next frame is clip time 0; a bone with no key left keeps its last one, at time 0.
// A clip with no more than `frames` frames is an InputError at `where` naming the file.
void drop_leading_frames(MotionClip& clip, int frames, const core::SourceMark& where = {});

double clip_time_s(const MotionSpec& spec, double duration_s, double t_scene_s);

// Local transforms of every bone at clip time t (clamped into the key range): positions and
// scales interpolated linearly, rotations by quaternion slerp between the two nearest keys.
void sample_local(const MotionClip& clip, double clip_t_s, std::vector<Eigen::Affine3d>& local);

// Shortest-arc spherical linear interpolation (q and -q are the same rotation).
Eigen::Quaterniond slerp_shortest(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double u);

}  // namespace mvskel::sim::humans
