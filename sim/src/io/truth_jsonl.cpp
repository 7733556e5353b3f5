#include "mvskel/sim/io/truth_jsonl.hpp"

#include <limits>

namespace mvskel::sim::io {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json vec(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

template <int N>
Eigen::Matrix<double, N, 1> to_vec(const nlohmann::json& j, const core::SourceMark& where, const char* field) {
  if (!j.is_array() || j.size() != N)
    throw core::InputError(where,
                           std::string("field '") + field + "' must be an array of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    // nlohmann::json writes a NaN as null (JSON has no NaN): read it back as NaN.
    const nlohmann::json& e = j[static_cast<std::size_t>(i)];
    if (e.is_null()) {
      v[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (!e.is_number())
      throw core::InputError(
          where, std::string("field '") + field + "' must be an array of " + std::to_string(N) + " numbers");
    v[i] = e.get<double>();
  }
  return v;
}

core::Visibility visibility_from(const std::string& s, const core::SourceMark& where) {
  for (core::Visibility v : {core::Visibility::Visible, core::Visibility::OutOfView, core::Visibility::OccludedByOther,
                             core::Visibility::SelfOccluded})
    if (core::visibility_name(v) == s) return v;
  throw core::InputError(where, "unknown visibility '" + s + "'");
}

}  // namespace

nlohmann::json truth_to_json(const core::FrameTruth& t, const std::string& camera_name) {
  nlohmann::json people = nlohmann::json::array();
  for (const core::PersonView& p : t.people) {
    nlohmann::json joints = nlohmann::json::object();
    for (int i = 0; i < core::kNumJoints; ++i) {
      joints[std::string(core::joint_name(static_cast<core::Joint>(i)))] = {
          {"p_world_m", vec(p.p_world_m[i])},
          {"p_colour_m", vec(p.p_colour_m[i])},
          {"uv_colour_px", vec(p.uv_colour_px[i])},
          {"uv_depth_px", vec(p.uv_depth_px[i])},
          {"visibility", std::string(core::visibility_name(p.visibility[i]))}};
    }
    people.push_back({{"person_id", p.person_id}, {"mask_area_px", p.mask_area_px}, {"joints", joints}});
  }
  return {{"camera_index", t.camera_index}, {"camera_name", camera_name}, {"frame_index", t.frame_index},
          {"stamp_s", t.stamp_s}, {"people", people}};
}

core::FrameTruth truth_from_json(const nlohmann::json& j, const core::SourceMark& where) {
  try {
    core::FrameTruth t;
    t.camera_index = j.at("camera_index").get<int>();
    t.frame_index = j.at("frame_index").get<std::uint64_t>();
    t.stamp_s = j.at("stamp_s").get<double>();
    for (const auto& pj : j.at("people")) {
      core::PersonView p;
      p.person_id = pj.at("person_id").get<int>();
      p.mask_area_px = pj.value("mask_area_px", 0);
      const auto& joints = pj.at("joints");
      for (auto it = joints.begin(); it != joints.end(); ++it) {
        const int i = core::index(core::parse_joint(it.key(), where));
        const auto& jj = it.value();
        p.p_world_m[i] = to_vec<3>(jj.at("p_world_m"), where, "p_world_m");
        p.p_colour_m[i] = to_vec<3>(jj.at("p_colour_m"), where, "p_colour_m");
        p.uv_colour_px[i] = to_vec<2>(jj.at("uv_colour_px"), where, "uv_colour_px");
        p.uv_depth_px[i] = to_vec<2>(jj.at("uv_depth_px"), where, "uv_depth_px");
        p.visibility[i] = visibility_from(jj.at("visibility").get<std::string>(), where);
      }
      t.people.push_back(p);
    }
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(where, std::string("bad ground-truth record: ") + e.what());
  }
}

}  // namespace mvskel::sim::io
