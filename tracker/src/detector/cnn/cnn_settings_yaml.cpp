#include "mvskel/core/yaml_reader.hpp"
#include "mvskel/tracker/cnn_backend.hpp"

namespace mvskel {

CnnSettings parse_cnn_settings(const YAML::Node& node, const std::string& file) {
  CnnSettings s;
  if (!node.IsDefined() || node.IsNull()) return s;
  using yaml::Range;
  yaml::MapReader m = yaml::Value(node, file, "detector.cnn")
                          .as_map({"model", "model_path", "num_threads", "keypoint_threshold", "person_threshold",
                                   "max_people", "tiling", "tile_overlap", "crop_margin", "duplicate_iou",
                                   "posenet_local_max_radius", "posenet_nms_radius_px"});
  if (auto v = m.find("model"))
    s.model = v->as_enum<CnnModel>({{"movenet", CnnModel::MoveNetMultiPose}, {"posenet", CnnModel::PoseNet}});
  s.model_path = m.string_or("model_path", s.model_path);
  s.num_threads = static_cast<int>(m.integer_or("num_threads", s.num_threads, 1, 64));
  s.keypoint_threshold = static_cast<float>(m.number_or("keypoint_threshold", s.keypoint_threshold, Range::probability()));
  s.person_threshold = static_cast<float>(m.number_or("person_threshold", s.person_threshold, Range::probability()));
  s.max_people = static_cast<int>(m.integer_or("max_people", s.max_people, 1, 6));
  if (auto v = m.find("tiling"))
    s.tiling = v->as_enum<CnnTiling>({{"full_frame", CnnTiling::FullFrame},
                                      {"tiles_2x1", CnnTiling::Tiles2x1},
                                      {"person_crops", CnnTiling::PersonCrops}});
  s.tile_overlap = m.number_or("tile_overlap", s.tile_overlap, Range::half_open(0.0, 0.5));
  s.crop_margin = m.number_or("crop_margin", s.crop_margin, Range::closed(0.0, 2.0));
  s.duplicate_iou = m.number_or("duplicate_iou", s.duplicate_iou, Range::probability());
  s.posenet_local_max_radius = static_cast<int>(m.integer_or("posenet_local_max_radius", s.posenet_local_max_radius, 0, 10));
  s.posenet_nms_radius_px = m.number_or("posenet_nms_radius_px", s.posenet_nms_radius_px, Range::positive());
  m.finish();
  return s;
}

}  // namespace mvskel
