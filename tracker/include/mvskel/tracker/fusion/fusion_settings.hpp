#pragma once
// Parameters of the fusion node (docs/fusion.md explains each and where its default comes from),
// and the strict parser for a scene's `tracker:` section.
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mvskel/core/joints.hpp"
#include "mvskel/tracker/fusion/ukf.hpp"

namespace mvskel::tracker::fusion {

// Noise of one joint's lifted observation in the camera frame: sigma_lateral across the viewing
// ray and sigma_depth along it, each growing with the depth z: sigma_lateral(z) = sigma_lateral_m +
// lateral_per_m * z, sigma_depth(z) = sigma_depth_m + depth_per_m2 * z^2 (Kinect ToF depth noise
// grows ~z^2, shared/notes/kinect-v2.md; a fixed pixel error grows ~z across the ray). The
// isotropic 0.0346 m is the paper's: the original used 30 (2 * 0.06)^2 / 12 = 0.036 m^2, the
// variance of a uniform +-6 cm error times the frame rate, which has no place in a variance.
struct JointNoise {
  double sigma_lateral_m = 0.0346;
  double lateral_per_m = 0.0;
  double sigma_depth_m = 0.0346;
  double depth_per_m2 = 0.0;

  double lateral_m(double z_m) const { return sigma_lateral_m + lateral_per_m * z_m; }
  double depth_m(double z_m) const { return sigma_depth_m + depth_per_m2 * z_m * z_m; }
};

// What a lifted joint is to the joint filters.
enum class MeasurementKind {
  // The paper: the lifted 3D point, with the covariance of its joint's JointNoise aligned with the
  // viewing ray (isotropic when lateral and depth sigmas agree).
  Position,
  // Beyond the paper: the 2D keypoint as a projective measurement (its normalised image
  // coordinates, noise sigma_lateral(z) / z), then the depth along the ray as a second, scalar
  // measurement applied only when it agrees with the track (docs/fusion.md section 4).
  Bearing,
};

// The measurement model of the joint filters. The defaults of `joint` come from
// `mvskel calibrate-noise` on the training scene (docs/fusion.md section 2 gives the command);
// `isotropic_paper_noise()` gives the paper's.
struct MeasurementNoise {
  MeasurementKind kind = MeasurementKind::Bearing;
  core::JointArray<JointNoise> joint = fitted_joint_noise();
  // Bearing model: a lifted depth is applied when its squared innovation over its variance (1 dof)
  // is within chi_square_quantile(depth_gate_probability, 1); refusals are counted
  // (FusionStats::depths_rejected). Joints the lifter could not place (no depth, or a depth far from
  // the skeleton's) but whose 2D confidence is at least bearing_min_confidence give a bearing alone.
  double depth_gate_probability = 0.99;
  double bearing_min_confidence = 0.5;
  // The along-ray standard deviation a joint's filter starts with: a lifted depth can be the floor
  // or the wall behind a thin limb, which the gate cannot yet tell at a first observation.
  double initial_depth_sigma_m = 0.25;

  // The per-joint noise `mvskel calibrate-noise` fitted for a detector backend or calibration name
  // (the CNN backends share MoveNet's; calibration_for_backend), compiled in from
  // tracker/calibration/<name>.yaml.
  static core::JointArray<JointNoise> fitted_joint_noise(std::string_view backend = "simulated");
  static core::JointArray<JointNoise> isotropic_paper_noise();
};

struct AssociationSettings {
  double gate_probability = 0.999;     // the gate is chi_square_quantile(p, 2): 13.8155
  // A second, Euclidean gate on the ground plane: a track unseen for a while has a wide covariance
  // and would pass the chi-square gate for a detection anywhere in the room.
  double max_distance_m = 1.5;
  bool log_det_term = true;            // cost = d^2 + ln det S (the negative log-likelihood)
  double confidence_weight = 0.0;      // + w (1 - skeleton confidence), the original's extra term
  double centroid_sigma_m = 0.10;      // spread of the centroid about the body axis (posture)
  double centroid_accel_psd_m2ps3 = 2.0;  // white-acceleration density of walking people
  double centroid_velocity_variance_m2ps2 = 1.0;  // at track creation
};

// The original's process noise: acceleration variance 100 per step of dt = 1/30 (discrete white
// noise); as a continuous density that keeps its per-step velocity variance at 30 Hz, 100 / 30.
inline constexpr double kPaperAccelPsd_m2ps3 = 100.0 / 30.0;

struct JointFilterSettings {
  // White-acceleration density of a joint: sigma_a^2 tau for limb accelerations of sigma_a ~ 10
  // m/s^2 correlated over tau ~ 0.1 s, and the best of a grid (3.3, 5, 10, 15, 20, 30) on the
  // training scene with both the openpose_like and the perfect detector (docs/fusion.md section
  // 4). The original's is kPaperAccelPsd_m2ps3 (paper_fusion_settings).
  double accel_psd_m2ps3 = 10.0;
  MeasurementNoise noise;
  double initial_velocity_variance_m2ps2 = 1.0;
  // A joint unseen for longer is no longer output, and its next observation restarts its filter
  // (a constant-velocity extrapolation over seconds is meaningless).
  double reset_after_s = 1.0;
  // ... and sooner once its predicted position is this uncertain (per-axis sigma, sqrt(trace(P_p)/3)):
  // unseen, a constant-velocity joint drifts by its velocity error; at the default accel_psd and
  // 30 Hz updates the bound is reached some 0.2 s after the last observation. Beyond the paper,
  // which outputs every joint of a live track; a large value (1e9) leaves reset_after_s to decide.
  double max_output_sigma_m = 0.15;
  // Per-joint outlier gate (beyond the paper): an observation whose innovation has a squared
  // Mahalanobis distance above chi_square_quantile(outlier_gate_probability, 3) is not applied
  // (counted in FusionStats::joints_gated_out). 0 switches the gate off (the paper applies every
  // valid joint). After outlier_reset_after consecutive gated observations of a joint its filter
  // re-initialises at the observation: the filter, not the detector, has lost that joint.
  // On by default: docs/fusion.md section 4 gives the measured effect.
  double outlier_gate_probability = 0.999;
  int outlier_reset_after = 5;
  // Left/right check of the limb chains (beyond the paper; docs/fusion.md section 4): before the
  // update, an arm or leg chain whose labels fail the chi-square test at this probability against
  // the track's prediction (3 dof per joint compared) while its mirror passes it is mirrored
  // (FusionStats::chains_mirrored). After left_right_track_flip_after consecutive mirrored
  // detections of a chain, the track's own chain is taken to be the mirrored one (it started from
  // a mislabelled view): its filters are exchanged and the detections applied as labelled
  // (FusionStats::track_chains_flipped). 0, the default, switches the check off as in the paper:
  // measured, it gains little over the outlier gate, which already refuses a mirrored chain, and
  // loses a little on the simulated OpenPose-like detector (docs/fusion.md section 4); 0.999 on.
  double left_right_gate_probability = 0.0;
  int left_right_track_flip_after = 5;
  // Bone-length prior (beyond the paper): a person's limb bones (upper arms, forearms, thighs,
  // shanks: kBones) keep their length. Each track estimates each bone's length online, the median
  // of its last kBoneLengthWindow fused lengths taken when both ends were observed; from
  // bone_length_min_samples on, every update ends with a pseudo-measurement of the child joint's
  // distance from its parent's fused position: that median, with noise bone_length_sigma_m
  // (FusionStats::bone_length_updates). It pulls a limb end lifted onto the wall behind, or slid
  // along a ray, back towards the sphere its bone allows; the parent's spread along the bone adds
  // to the noise. It acts in networks of two or more cameras only (with one, a refused limb end
  // would have it as its only along-ray information). 0 switches it off (the paper's system).
  // 3 cm: the best of a grid (0.01, 0.02, 0.03, 0.04, 0.06) on the training scene with the
  // openpose_like detector, then confirmed there with MoveNet and with the perfect detector
  // (docs/fusion.md section 4).
  double bone_length_sigma_m = 0.03;
  int bone_length_min_samples = 15;
  UkfParams ukf;
};

struct LifeCycleSettings {
  double min_confidence = 0.3;     // a skeleton below this never starts a track
  int min_valid_joints = 8;        // nor one with fewer valid joints (the original's detector rule)
  int validate_after = 3;          // detections (the original)
  double timeout_validated_s = 8.0;    // unseen this long: removed (the original)
  double timeout_unvalidated_s = 2.4;  // never validated (the original)
  double duplicate_radius_m = 0.35;    // no new track this close (ground plane) to an existing one
  int max_tracks = 64;                 // bound on the track set; more new tracks are refused
};

struct ConfidenceSettings {
  // Output joint confidence = exp(-unseen / recency_tau_s) * s^2 / (s^2 + trace(P_p)/3), s =
  // sigma_ref_m: 1 for a joint just seen with a tight filter, falling as it ages or spreads.
  double recency_tau_s = 0.5;
  double sigma_ref_m = 0.05;
};

struct FusionSettings {
  // Detections are buffered and applied in stamp order once the newest stamp seen (or the time
  // the fusion was told, Fusion::advance_to) is late_window_s past them; anything older than that
  // on arrival is dropped (and counted).
  double late_window_s = 0.15;
  AssociationSettings association;
  JointFilterSettings joint_filter;
  LifeCycleSettings life_cycle;
  ConfidenceSettings confidence;
  std::vector<int> maf_windows{30, 40};  // MAF_k baselines carried on the same associations
};

// The paper's fusion (section III-C and the original implementation): every valid joint is a 3D
// position with the isotropic noise of MeasurementNoise::isotropic_paper_noise(), no per-joint
// outlier gate, and every joint of a live track output until reset_after_s. What stays beyond the
// original is what fixes its defects (docs/fusion.md section 8: the chi-square gate value, capture
// stamps, the continuous process noise, no output of uninitialised joints). `tracker: preset: paper`.
FusionSettings paper_fusion_settings();

// Parses a `tracker:` section (the node itself, not its parent). Every key is optional; an unknown
// key, a wrong type or a value out of range is an InputError at file:line:col of the node.
// `preset: paper` starts from paper_fusion_settings() (whatever the key order), the other keys
// override it. `backend` names the detector backend, or the calibration
// (detector::DetectorSettings::calibration), whose fitted noise is the default
// (MeasurementNoise::fitted_joint_noise).
FusionSettings parse_fusion_settings(const YAML::Node& node, const std::string& file,
                                     std::string_view backend = "simulated");

}  // namespace mvskel::tracker::fusion
