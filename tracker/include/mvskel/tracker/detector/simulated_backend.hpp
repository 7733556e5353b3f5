#pragma once
// A simulated 2D pose detector: it reads the simulator's ground truth (GT 2D joints, visibility,
// instance and body-part label images) and imitates the errors of a bottom-up CNN such as OpenPose
// (the paper's 2D estimator, section III-B). It is the fast path for sweeps and CI; the error model
// and its presets are described in docs/detector.md.
//
// The truth comes from a TruthSource handed over at construction, never through the detector's
// interface: the detector and every real backend see frames only, and a camera node runs the same
// code with a CNN or with this backend.
//
// Every random draw comes from Rng::stream(seed, camera_index, frame_index, person_id + 1) (false
// positives: a stream of their own), so the same truth and seed give the same skeletons whatever
// the order in which cameras or frames are processed, and a person's errors do not change when
// someone else enters the view.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mvskel/core/frame.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/tracker/detector/pose_backend.hpp"
#include "mvskel/tracker/detector/simulated_params.hpp"

namespace mvskel::tracker::detector {

// Where the simulated backend finds the exact ground truth of the frame it is asked about: the
// simulator's capture in `bench`, a rendered folder's ground_truth.jsonl in `detect`, the
// ground-truth topic in a camera node. Returns null when it has none for that frame.
using TruthSource = std::function<const core::FrameTruth*(const core::RgbdFrame& frame)>;

// A TruthSource for drivers that hand the detector one capture at a time: post() the capture's
// truth, then detect its frame. The slot must outlive the backends given its source().
class TruthSlot {
 public:
  void post(const core::FrameTruth* truth) { truth_ = truth; }
  TruthSource source() const {
    return [this](const core::RgbdFrame&) { return truth_; };
  }

 private:
  const core::FrameTruth* truth_ = nullptr;
};

class SimulatedBackend : public PoseBackend2D {
 public:
  // Throws InputError when a parameter is out of range (validate) or `truth` is empty.
  SimulatedBackend(SimulatedBackendParams params, std::uint64_t seed, TruthSource truth);

  std::string name() const override { return "simulated:" + params_.preset; }
  // InputError when the source has no truth for the frame, or the truth belongs to another camera
  // or frame, or its label images do not match the colour image. The colour image is only used
  // for its size.
  std::vector<Skeleton2D> detect(const core::RgbdFrame& frame) override;

  const SimulatedBackendParams& params() const { return params_; }

 private:
  SimulatedBackendParams params_;
  std::uint64_t seed_;
  TruthSource truth_;
};

}  // namespace mvskel::tracker::detector
