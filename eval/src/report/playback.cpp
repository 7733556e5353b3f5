#include "mvskel/eval/report/playback.hpp"

#include <cmath>

namespace mvskel::eval::report {
namespace {

// Millimetres as integers: sub-millimetre digits are noise at the tracker's ~50 mm errors and
// would triple the page's size.
nlohmann::json mm(double v_m) { return static_cast<long long>(std::lround(1000.0 * v_m)); }

nlohmann::json people_json(const std::vector<metrics::EstimatedPerson>& people) {
  nlohmann::json out = nlohmann::json::array();
  for (const metrics::EstimatedPerson& p : people) {
    nlohmann::json joints = nlohmann::json::array();
    for (int j = 0; j < core::kNumJoints; ++j)
      for (int a = 0; a < 3; ++a) joints.push_back(p.valid[j] ? mm(p.p_world_m[j][a]) : nlohmann::json(nullptr));
    out.push_back({{"id", p.id}, {"j", std::move(joints)}});
  }
  return out;
}

}  // namespace

nlohmann::json to_json(const Playback& playback) {
  nlohmann::json cameras = nlohmann::json::array();
  for (const core::RigCamera& c : playback.cameras) {
    const Eigen::Matrix<double, 3, 4> T = c.T_world_colour.matrix().topRows<3>();
    nlohmann::json t = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 4; ++k) t.push_back(T(r, k));
    const core::PinholeCamera& k = c.calib.colour;
    cameras.push_back({{"name", c.name}, {"T", std::move(t)}, {"fx", k.fx_px}, {"fy", k.fy_px}, {"cx", k.cx_px},
                       {"cy", k.cy_px}, {"w", k.width_px}, {"h", k.height_px}});
  }
  nlohmann::json frames = nlohmann::json::array();
  for (const PlaybackFrame& f : playback.frames) {
    nlohmann::json methods = nlohmann::json::object();
    for (const auto& [name, people] : f.methods) methods[name] = people_json(people);
    frames.push_back({{"t", std::round(f.stamp_s * 1e4) / 1e4}, {"truth", people_json(f.truth)}, {"methods", methods}});
  }
  return {{"room", {{"size_m", {playback.room_size_m.x(), playback.room_size_m.y()}}, {"wall_height_m", playback.wall_height_m}}},
          {"cameras", std::move(cameras)},
          {"frames", std::move(frames)}};
}

}  // namespace mvskel::eval::report
