#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "mvskel/core/error.hpp"
#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

// A model file named in the scene: relative to the scene file's folder (as the scene's other
// paths), and it must exist, so that the error points at the value that names it.
std::string model_file(const core::yaml::Value& v, const std::string& scene_file) {
  const std::string text = v.as_string();
  if (text.empty()) v.fail("empty path");
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::absolute(scene_file).parent_path() / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    v.fail("file not found: " + p.string() +
           (std::filesystem::path(text).is_relative() ? " (relative paths start at the scene file's folder)" : "") +
           "; mvskel does not ship OpenPose's models (OpenPose's models/getModels.sh downloads them)");
  return p.string();
}

OpenPoseSettings parse_openpose(const core::yaml::Value& value, const std::string& file) {
  using core::yaml::Range;
  OpenPoseSettings s;
  core::yaml::MapReader m = value.as_map({"model", "prototxt", "caffemodel", "input_size", "upsample", "peak_threshold",
                                    "paf_threshold", "paf_min_above", "min_parts", "min_person_score"});
  if (auto v = m.find("model"))
    s.model = v->as_enum<OpenPoseModel>({{"body_25", OpenPoseModel::Body25}, {"coco", OpenPoseModel::Coco18}});
  const auto required_file = [&](const char* key, const char* what) {
    return model_file(m.get(key, std::string("detector.cnn.openpose.") + key + ": the path of your copy of OpenPose's " +
                                     what + "; mvskel does not ship OpenPose's models"),
                      file);
  };
  s.prototxt_path = required_file("prototxt", "pose_deploy*.prototxt");
  s.caffemodel_path = required_file("caffemodel", ".caffemodel");
  if (auto v = m.find("input_size")) {
    const std::vector<double> wh = v->as_numbers(2, Range::closed(16, 4096));
    for (double d : wh)
      if (d != std::floor(d) || int(d) % 16 != 0) v->fail("expected [width, height], multiples of 16 (the network's pooling and OpenPose's rounding)");
    s.input_width = int(wh[0]);
    s.input_height = int(wh[1]);
  }
  s.upsample = m.int_or("upsample", s.upsample, 1, 8);
  s.peak_threshold = static_cast<float>(m.number_or("peak_threshold", s.peak_threshold, Range::probability()));
  s.paf_threshold = static_cast<float>(m.number_or("paf_threshold", s.paf_threshold, Range::probability()));
  s.paf_min_above = static_cast<float>(m.number_or("paf_min_above", s.paf_min_above, Range::half_open(0.0, 1.0)));
  s.min_parts = m.int_or("min_parts", s.min_parts, 1, 25);
  s.min_person_score = static_cast<float>(m.number_or("min_person_score", s.min_person_score, Range::non_negative()));
  m.finish();
  return s;
}

CnnTiling tiling_value(const core::yaml::Value& v) {
  return v.as_enum<CnnTiling>({{cnn_tiling_name(CnnTiling::FullFrame), CnnTiling::FullFrame},
                               {cnn_tiling_name(CnnTiling::Tiles2x1), CnnTiling::Tiles2x1},
                               {cnn_tiling_name(CnnTiling::PersonCrops), CnnTiling::PersonCrops}});
}

}  // namespace

CnnTiling parse_cnn_tiling(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined() || node.IsNull() || !node.IsMap() || !node["tiling"].IsDefined()) return CnnSettings{}.tiling;
  return tiling_value(core::yaml::Value(node["tiling"], file, "detector.cnn.tiling"));
}

CnnSettings parse_cnn_settings(const YAML::Node& node, const std::string& file, std::optional<CnnModel> backend_model) {
  CnnSettings s;
  if (backend_model) s.model = *backend_model;
  const bool absent = !node.IsDefined() || node.IsNull();
  if (absent) {
    if (s.model == CnnModel::OpenPose)
      throw core::InputError(core::SourceMark{file, 0, 0}, "detector.cnn.openpose: required for the OpenPose backend "
                                               "(prototxt and caffemodel: your copies of OpenPose's model files)");
    return s;
  }
  using core::yaml::Range;
  core::yaml::MapReader m = core::yaml::Value(node, file, "detector.cnn")
                          .as_map({"model", "model_path", "num_threads", "keypoint_threshold", "person_threshold",
                                   "max_people", "tiling", "tile_overlap", "crop_margin", "duplicate_iou",
                                   "posenet_local_max_radius", "posenet_nms_radius_px", "openpose"});
  if (auto v = m.find("model")) {
    const CnnModel chosen = v->as_enum<CnnModel>(
        {{"movenet", CnnModel::MoveNetMultiPose}, {"posenet", CnnModel::PoseNet}, {"openpose", CnnModel::OpenPose}});
    if (backend_model && chosen != *backend_model)
      v->fail(std::string("'") + cnn_model_name(chosen) + "' contradicts detector.backend: " + cnn_model_name(*backend_model) +
              " (use backend: cnn to choose the model here)");
    s.model = chosen;
  }
  s.model_path = m.string_or("model_path", s.model_path);
  s.num_threads = m.int_or("num_threads", s.num_threads, 1, 64);
  s.keypoint_threshold = static_cast<float>(m.number_or("keypoint_threshold", s.keypoint_threshold, Range::probability()));
  s.person_threshold = static_cast<float>(m.number_or("person_threshold", s.person_threshold, Range::probability()));
  if (auto v = m.find("max_people")) {
    // MoveNet decodes at most 6 people per inference; OpenPose's grouping has no such limit
    // (its own cap is POSE_MAX_PEOPLE, 96 candidates per part).
    s.max_people = static_cast<int>(v->as_integer(1, 96));
    if (s.model != CnnModel::OpenPose && s.max_people > 6)
      v->fail("at most 6 for " + std::string(cnn_model_name(s.model)) + " (MoveNet MultiPose's maximum per inference)");
  }
  if (auto v = m.find("tiling")) s.tiling = tiling_value(*v);
  s.tile_overlap = m.number_or("tile_overlap", s.tile_overlap, Range::half_open(0.0, 0.5));
  s.crop_margin = m.number_or("crop_margin", s.crop_margin, Range::closed(0.0, 2.0));
  s.duplicate_iou = m.number_or("duplicate_iou", s.duplicate_iou, Range::probability());
  s.posenet_local_max_radius = m.int_or("posenet_local_max_radius", s.posenet_local_max_radius, 0, 10);
  s.posenet_nms_radius_px = m.number_or("posenet_nms_radius_px", s.posenet_nms_radius_px, Range::positive());
  if (auto v = m.find("openpose")) {
    if (s.model != CnnModel::OpenPose) v->fail("only for the OpenPose model (model: openpose or backend: openpose)");
    s.openpose = parse_openpose(*v, file);
  } else if (s.model == CnnModel::OpenPose) {
    m.fail("missing required key 'openpose' for the OpenPose backend (detector.cnn.openpose.prototxt and "
           ".caffemodel: your copies of OpenPose's model files)");
  }
  m.finish();
  return s;
}

const char* cnn_tiling_name(CnnTiling t) {
  return t == CnnTiling::FullFrame ? "full_frame" : t == CnnTiling::Tiles2x1 ? "tiles_2x1" : "person_crops";
}

const char* cnn_model_name(CnnModel m) {
  return m == CnnModel::PoseNet ? "posenet" : m == CnnModel::OpenPose ? "openpose" : "movenet";
}

std::string default_models_dir() {
  // The same rule as tools/models/fetch-models.sh, which writes the cache.
  if (const char* dir = std::getenv("MVSKEL_MODELS_DIR"); dir && *dir) return dir;
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.cache/mvskel/models";
}

std::string default_model_path(CnnModel model) {
  return default_models_dir() + (model == CnnModel::PoseNet ? "/posenet.onnx" : "/movenet-multipose.onnx");
}

}  // namespace mvskel::tracker::detector::cnn
