// The single-view detector: 2D backend + lifting (section III-B).
#include "mvskel/tracker/detector/detector.hpp"

#include <string>

#include <opencv2/core.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/simulated_backend.hpp"

namespace mvskel::tracker::detector {
namespace {

std::string size_of(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

std::string frame_label(const core::RgbdFrame& f) {
  return "camera '" + f.camera_name + "' (index " + std::to_string(f.camera_index) + ") frame " +
         std::to_string(f.frame_index);
}

}  // namespace

void check_detector_input(const core::RgbdFrame& f, const core::PinholeCamera& colour) {
  const std::string who = "detector: " + frame_label(f) + ": ";
  if (f.colour_bgr.empty()) throw core::InputError(who + "the colour image is empty");
  if (f.colour_bgr.type() != CV_8UC3)
    throw core::InputError(who + "the colour image has OpenCV type " + std::to_string(f.colour_bgr.type()) +
                     ", expected CV_8UC3 (BGR, 8 bits)");
  if (f.colour_bgr.cols != colour.width_px || f.colour_bgr.rows != colour.height_px)
    throw core::InputError(who + "the colour image is " + size_of(f.colour_bgr) +
                           " but the colour camera's calibration is " + std::to_string(colour.width_px) + "x" +
                           std::to_string(colour.height_px));
  if (f.registered_depth_m.empty()) throw core::InputError(who + "the registered depth image is empty");
  if (f.registered_depth_m.type() != CV_32FC1)
    throw core::InputError(who + "the registered depth image has OpenCV type " +
                           std::to_string(f.registered_depth_m.type()) + ", expected CV_32FC1 (metres)");
  if (f.registered_depth_m.size() != f.colour_bgr.size())
    throw core::InputError(who + "the registered depth image is " + size_of(f.registered_depth_m) +
                     ", it must match the colour image (" + size_of(f.colour_bgr) + ")");
}

Detector::Detector(std::unique_ptr<PoseBackend2D> backend, const core::PinholeCamera& colour, LifterSettings lifting)
    : backend_(std::move(backend)), lifter_(colour, lifting) {
  if (!backend_) throw core::InputError("detector: no 2D pose backend given");
}

core::Detection Detector::detect(const core::RgbdFrame& frame) {
  check_detector_input(frame, lifter_.camera());
  core::Detection d;
  d.camera_index = frame.camera_index;
  d.camera_name = frame.camera_name;
  d.frame_index = frame.frame_index;
  // The skeletons were found in the colour image: its capture time, never the processing time.
  d.stamp_s = frame.colour_stamp_s;
  d.skeletons = lifter_.lift_all(backend_->detect(frame), frame.registered_depth_m);
  return d;
}

Detector make_simulated_detector(const DetectorSettings& settings, const core::PinholeCamera& colour,
                                 std::uint64_t default_seed, TruthSource truth) {
  if (settings.backend != "simulated")
    throw core::InputError("detector: make_simulated_detector was asked for backend '" + settings.backend +
                     "'; that backend is built by its own module and handed to the Detector constructor");
  return Detector(std::make_unique<SimulatedBackend>(settings.simulated, settings.seed.value_or(default_seed), std::move(truth)), colour,
                  settings.lifting_for(settings.backend));
}

}  // namespace mvskel::tracker::detector
