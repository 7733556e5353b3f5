#pragma once
// Parameter sweeps (issue 7, `mvskel sweep`, docs/sweep.md): a grid over scene, sensor, detector
// and tracker parameters, one bench run per grid point. Each point patches the base scene's YAML
// text and goes through the normal strict loader, so a sweep can vary anything a scene can say and
// a bad value gets the loader's own error.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/scene/scene.hpp"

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

// Reads and checks a sweep file (errors `sweep.yaml:LINE:COL: message`): keys, the base scene's
// existence, non-empty value lists, the path syntax. Does not yet try the values on the scene.
SweepSpec load_sweep(const std::filesystem::path& file);

// The Cartesian product of the axes (and seeds), in grid order.
std::vector<SweepPoint> expand_grid(const SweepSpec& spec);

// The base scene's YAML text with the point's values (and the sweep's duration / backend / seed
// overrides) applied. A path that cannot be applied to the scene (an index past the end, a
// sequence where a mapping is needed) is an InputError at the axis' mark in the sweep file.
std::string patched_scene_text(const SweepSpec& spec, const SweepPoint& point);

// Loads the patched scene through sim::parse_scene and checks its detector / tracker sections with
// the tracker's parsers. A rejection becomes an InputError at the sweep file's mark of the
// offending axis value, naming the path, the value and the loader's message.
sim::scene::Scene load_point_scene(const SweepSpec& spec, const SweepPoint& point);

// Checks every axis value alone, then every grid point, before any run starts.
void validate_sweep(const SweepSpec& spec, const std::vector<SweepPoint>& points);

// The parameters of a point as JSON {axis name: value, ..., "seed": s} and a fingerprint of
// everything that determines its result (the patched scene text); a stored result is reused only
// when both match.
nlohmann::json point_parameters(const SweepSpec& spec, const SweepPoint& point);
std::string point_fingerprint(const SweepSpec& spec, const SweepPoint& point);

// Runs one point end to end (run_bench) and returns its result record: run id, parameters,
// fingerprint, the key figures (sweep_metric_names()) and wall seconds.
nlohmann::json run_sweep_point(const SweepSpec& spec, const SweepPoint& point);

// The figures of a result record, in CSV column order: MPJPE, reprojection on C0, PCK@100 and
// coverage per method (UKF, MAF_30, MAF_40, raw), then MOTA, IDF1, id switches, captures.
const std::vector<std::string>& sweep_metric_names();

// results.csv: one row per finished run in grid order (`results[i]` null: not finished, no row);
// columns run, run_id, seed, the axes, the figures. No wall-clock column: the file is a pure
// function of the results (wall times go to wall_times.csv).
std::string sweep_results_csv(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                              const std::vector<nlohmann::json>& results);
std::string sweep_wall_times_csv(const std::vector<SweepPoint>& points, const std::vector<nlohmann::json>& results);

// PNG plots into `dir`: each plot metric against each axis, one line per value of another axis
// (the first other axis in file order), y the mean over seeds and the remaining axes. Returns the
// files written.
std::vector<std::filesystem::path> write_sweep_plots(const std::filesystem::path& dir, const SweepSpec& spec,
                                                     const std::vector<SweepPoint>& points,
                                                     const std::vector<nlohmann::json>& results);

}  // namespace mvskel::pipeline
