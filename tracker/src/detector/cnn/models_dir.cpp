#include <cstdlib>
#include <string>

#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"

namespace mvskel::tracker::detector::cnn {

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
