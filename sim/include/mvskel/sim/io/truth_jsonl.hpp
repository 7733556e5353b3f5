#pragma once
// Ground truth as JSON lines: one capture (one camera, one frame) per line, in capture order.
// Format in docs/formats.md ("ground_truth.jsonl"). The label images are stored as files beside it
// and are not part of the line.
#include <string>

#include <nlohmann/json.hpp>

#include "mvskel/core/ground_truth.hpp"

namespace mvskel::sim::io {

nlohmann::json truth_to_json(const core::FrameTruth& truth, const std::string& camera_name);
// Inverse of truth_to_json (images left empty). Throws InputError with `where` on a bad line.
core::FrameTruth truth_from_json(const nlohmann::json& j, const core::SourceMark& where);

}  // namespace mvskel::sim::io
