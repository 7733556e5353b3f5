#pragma once
// The single-view detector of section III-B: a 2D pose backend followed by the lifter (eq. 4-6).
// One runs per camera; its Detection carries the colour capture stamp, never the processing time
// (the original stamped at publish time).
#include <cstdint>
#include <memory>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/detection.hpp"
#include "mvskel/core/frame.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"
#include "mvskel/tracker/detector/lifter.hpp"
#include "mvskel/tracker/detector/pose_backend.hpp"
#include "mvskel/tracker/detector/simulated_backend.hpp"

namespace mvskel::tracker::detector {

// InputError naming the problem when the frame cannot be processed with this colour camera: empty
// or non-CV_8UC3 colour image, colour size not the camera's, registered depth missing, not CV_32FC1
// or not of the colour image's size.
void check_detector_input(const core::RgbdFrame& frame, const core::PinholeCamera& colour);

class Detector {
 public:
  Detector(std::unique_ptr<PoseBackend2D> backend, const core::PinholeCamera& colour, LifterSettings lifting);

  // The frame's skeletons, lifted to the colour camera's frame and stamped with the colour capture
  // time. InputError when the frame does not fit the camera (check_detector_input) or the backend
  // refuses it.
  core::Detection detect(const core::RgbdFrame& frame);

  const PoseBackend2D& backend() const { return *backend_; }
  const Lifter& lifter() const { return lifter_; }

 private:
  std::unique_ptr<PoseBackend2D> backend_;
  Lifter lifter_;
};

// A Detector for settings whose backend is "simulated", seeded with settings.seed or else
// `default_seed`, reading its ground truth from `truth`. Other backends are built by their own
// module (the CNN backend from settings.cnn) and handed to the Detector constructor; asking this
// function for one is an InputError saying so.
Detector make_simulated_detector(const DetectorSettings& settings, const core::PinholeCamera& colour,
                                 std::uint64_t default_seed, TruthSource truth);

}  // namespace mvskel::tracker::detector
