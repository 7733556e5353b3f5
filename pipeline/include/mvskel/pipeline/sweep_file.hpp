#pragma once
// Parameter sweeps (`mvskel sweep`, docs/sweep.md): a grid over scene, sensor, detector
// and tracker parameters, one bench run per grid point. Each point patches the base scene's YAML
// text and goes through the normal strict loader, so a sweep can vary anything a scene can say and
// a bad value gets the loader's own error.
//
// This header: the sweep file and the grid it spans.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mvskel/core/error.hpp"

namespace mvskel::pipeline {

// One axis of the grid: either a parameter path into the scene YAML with its values, or the
// camera count (the first N cameras of the scene; C0 stays camera 0).
struct SweepAxis {
  std::string name;             // CSV column and plot label
  std::string path;             // e.g. "cameras[*].sensor.depth.axial_scale"; empty for camera_count
  bool camera_count = false;
  std::vector<YAML::Node> values;  // as written in the sweep file (scalars or whole nodes)
  std::vector<core::SourceMark> value_marks;
  core::SourceMark mark;              // the axis' path (or camera_count) in the sweep file
};

struct SweepSpec {
  std::filesystem::path file;          // the sweep file
  std::filesystem::path base_scene;    // resolved against the sweep file's folder
  std::string base_text;               // the base scene's YAML text as read
  YAML::Node duration;                       // `duration_s` override as written (null: the scene's)
  std::optional<std::string> backend;        // `backend` override (detector.backend)
  std::vector<std::uint64_t> seeds;          // empty: the scene's own seed, one run per point
  std::vector<SweepAxis> axes;
  std::vector<std::string> plot_metrics;     // CSV metric columns to plot against each axis
};

// One run of the grid. `value_index[a]` indexes axes[a].values; `seed_index` indexes spec.seeds
// (-1 without seeds). Grid order: the first axis varies slowest, seeds fastest.
struct SweepPoint {
  std::size_t index = 0;
  std::vector<std::size_t> value_index;
  int seed_index = -1;
  std::string run_id;  // stable: a hash of the parameters (paths, values, seed), not of the order
};

// The figures of a result record, in CSV column order: MPJPE, reprojection on C0, PCK@100 and
// coverage per method (UKF, MAF_30, MAF_40, raw), then MOTA, IDF1, id switches, captures.
const std::vector<std::string>& sweep_metric_names();

// Reads and checks a sweep file (errors `sweep.yaml:LINE:COL: message`): keys, the base scene's
// existence, non-empty value lists, the path syntax. Does not yet try the values on the scene.
SweepSpec load_sweep(const std::filesystem::path& file);

// The Cartesian product of the axes (and seeds), in grid order.
std::vector<SweepPoint> expand_grid(const SweepSpec& spec);

}  // namespace mvskel::pipeline
