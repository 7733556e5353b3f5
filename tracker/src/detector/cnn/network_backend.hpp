#pragma once
// The CNN 2D backends, one per network (make_cnn_backend picks one): MoveNet MultiPose, PoseNet,
// OpenPose. They share everything but the network itself: the frame check, the image regions the
// network sees (cnn_settings.hpp CnnTiling), the merging of duplicates and the mapping to the
// 15-joint model (regions.hpp). Each network's input, output heads and decoder are its Impl, in
// movenet_backend.cpp, posenet_backend.cpp and openpose_backend.cpp.
//
// Construction throws InputError when the model file is missing (naming it, or for OpenPose the
// settings field, and `make models`) or does not load, or (OpenPose) when the network's output
// does not have the chosen model's channel count; detect() throws InputError when the frame's
// colour image is empty or not CV_8UC3.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "detector/cnn/regions.hpp"
#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"
#include "mvskel/tracker/detector/pose_backend.hpp"

namespace mvskel::tracker::detector::cnn {

template <CnnModel M>
class NetworkBackend final : public PoseBackend2D {
 public:
  explicit NetworkBackend(CnnSettings settings);
  ~NetworkBackend() override;
  std::string name() const override { return cnn_model_name(M); }
  std::vector<Skeleton2D> detect(const core::RgbdFrame& frame) override;

  // The network: its settings, `kKeypoints` (17 for the COCO models, 15 for OpenPose mapped
  // before the region logic so that its own NECK survives) and run(bgr, region) -> people.
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

using MoveNetBackend = NetworkBackend<CnnModel::MoveNetMultiPose>;
using PoseNetBackend = NetworkBackend<CnnModel::PoseNet>;
using OpenPoseBackend = NetworkBackend<CnnModel::OpenPose>;

// Instantiated once each, in the network's own source file, where its Impl is defined.
extern template class NetworkBackend<CnnModel::MoveNetMultiPose>;
extern template class NetworkBackend<CnnModel::PoseNet>;
extern template class NetworkBackend<CnnModel::OpenPose>;

template <CnnModel M>
NetworkBackend<M>::NetworkBackend(CnnSettings settings) {
  // Inference threads are process-wide in OpenCV; the target machine has 2 cores per camera.
  cv::setNumThreads(settings.num_threads);
  impl_ = std::make_unique<Impl>(std::move(settings));
}

template <CnnModel M>
NetworkBackend<M>::~NetworkBackend() = default;

template <CnnModel M>
std::vector<Skeleton2D> NetworkBackend<M>::detect(const core::RgbdFrame& frame) {
  check_colour(frame);
  const cv::Mat& bgr = frame.colour_bgr;
  return to_skeletons(detect_in_regions<Impl::kKeypoints>(
      bgr.size(), impl_->settings, [&](const cv::Rect& region) { return impl_->run(bgr, region); }));
}

}  // namespace mvskel::tracker::detector::cnn
