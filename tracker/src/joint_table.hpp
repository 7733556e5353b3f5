#pragma once
// A YAML mapping keyed by joint name ({r_wrist: ..., head: ...}), as the detector's and the
// fusion's settings both read one: unknown joint names are errors with a suggestion.
#include <string>
#include <vector>

#include "mvskel/core/joints.hpp"
#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::tracker {

// Calls on_joint(joint, value) for each entry of `table`, in file order.
template <class F>
void for_each_joint(const core::yaml::Value& table, F&& on_joint) {
  std::vector<std::string> names;
  for (int j = 0; j < core::kNumJoints; ++j) names.emplace_back(core::joint_name(static_cast<core::Joint>(j)));
  core::yaml::MapReader r = table.as_map(names);
  for (const std::string& key : r.present_keys()) on_joint(*core::joint_from_name(key), *r.find(key));
}

}  // namespace mvskel::tracker
