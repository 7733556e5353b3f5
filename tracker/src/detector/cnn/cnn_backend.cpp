#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"

#include "detector/cnn/network_backend.hpp"

namespace mvskel::tracker::detector::cnn {

std::unique_ptr<PoseBackend2D> make_cnn_backend(const CnnSettings& settings) {
  if (settings.model == CnnModel::PoseNet) return std::make_unique<PoseNetBackend>(settings);
  if (settings.model == CnnModel::OpenPose) return std::make_unique<OpenPoseBackend>(settings);
  return std::make_unique<MoveNetBackend>(settings);
}

}  // namespace mvskel::tracker::detector::cnn
