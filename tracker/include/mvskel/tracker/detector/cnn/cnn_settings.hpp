#pragma once
// Settings of the real 2D pose CNNs (cnn_backend.hpp): which model, where its file is, which image
// regions it sees, its thresholds; and the strict parser of a scene's `detector.cnn:` section.
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace mvskel::tracker::detector::cnn {

enum class CnnModel { MoveNetMultiPose, PoseNet, OpenPose };
// "movenet", "posenet", "openpose": the names the settings and the backends go by.
const char* cnn_model_name(CnnModel model);

// Which OpenPose network the Caffe files are: their output layouts differ (parts, limbs, PAF
// channels; poseParameters.cpp of OpenPose).
enum class OpenPoseModel {
  Body25,  // pose_deploy.prototxt + pose_iter_584000.caffemodel: 25 parts + background, 26 limbs
  Coco18,  // pose_deploy_linevec.prototxt + pose_iter_440000.caffemodel: 18 parts + background, 19 limbs
};

// OpenPose's grouping (its defaults, OpenPose flags / poseParameters.cpp): see openpose_decode.hpp.
struct OpenPoseSettings {
  OpenPoseModel model = OpenPoseModel::Body25;
  std::string prototxt_path;    // required; a scene file's relative path is relative to the scene file
  std::string caffemodel_path;  // required; same
  // The network input (width, height): OpenPose's default -1x368 on a 16:9 frame is 656x368.
  // Multiples of 16 (the network pools 3 times and OpenPose rounds to 16).
  int input_width = 656, input_height = 368;
  // Heatmaps are upsampled by this before peak finding (OpenPose: to the input resolution, i.e.
  // the stride, 8); 1 finds peaks on the stride-8 grid (faster, coarser).
  int upsample = 8;
  float peak_threshold = 0.05f;    // a peak's heatmap value must exceed this (OpenPose's NMS threshold)
  float paf_threshold = 0.05f;     // a line sample counts when PAF . unit(limb) exceeds this
  float paf_min_above = 0.95f;     // fraction of the samples that must count for a limb candidate
  int min_parts = 3;               // people with fewer parts are dropped
  float min_person_score = 0.4f;   // (sum of part and limb scores) / parts below: dropped
};

// Which image regions the network sees. The image is always letterboxed (aspect kept, black bars)
// into the network's input (square for MoveNet and PoseNet).
enum class CnnTiling {
  FullFrame,    // one inference on the whole frame (fastest)
  Tiles2x1,     // the left and right halves (with `tile_overlap`), one inference each: twice the
                // resolution on a 16:9 frame, for people that are small in the frame
  PersonCrops,  // the full frame, then one inference per found person on a square crop around it;
                // the crop's detection replaces the full frame's when it scores higher (keypoints
                // at a higher resolution; finds nobody the full frame missed)
};

struct CnnSettings {
  CnnModel model = CnnModel::MoveNetMultiPose;
  // ONNX file; empty: default_model_path(model), i.e. the `make models` cache.
  std::string model_path;
  // OpenCV's thread count for inference (cv::setNumThreads, process-wide): the target machine
  // has 2 cores per camera.
  int num_threads = 2;
  // A keypoint whose score is at or below this gets confidence 0 (= not found). 0.127 is the
  // threshold MoveNet MultiPose's own graph uses for its person score (stored as float16:
  // 0.126953125); the graph itself outputs keypoint scores unthresholded.
  float keypoint_threshold = 0.126953125f;
  // People whose score is below this are dropped. MoveNet's person score is the centre score
  // times the mean score of its keypoints above keypoint_threshold; PoseNet's is the mean
  // keypoint score. 0.2 is our choice (the model cards give none), see docs/cnn-backend.md.
  float person_threshold = 0.2f;
  int max_people = 6;  // MoveNet MultiPose decodes at most 6 people per inference (OpenPose: up to 96)
  // PersonCrops by default: re-detecting each person in a crop of its own halves MoveNet's 2D error on
  // rendered Kinect frames (docs/cnn-backend.md: median 9.2 -> 4.7 px) for one more inference per person.
  CnnTiling tiling = CnnTiling::PersonCrops;
  double tile_overlap = 0.1;  // Tiles2x1: each half extends this fraction of the width past the middle
  double crop_margin = 0.25;  // PersonCrops: the crop is the person's box grown by this on each side
  // Two detections (from overlapping tiles or crops) are the same person when the boxes around
  // their keypoints overlap by more than this (intersection over union); the better one is kept.
  double duplicate_iou = 0.5;
  // PoseNet only: a part must be a local maximum of the heatmap within this radius (grid cells)
  // to start a person, and two people's same keypoints closer than nms_radius_px (input pixels)
  // mean the second is not a new person (tfjs posenet's defaults: 1 and 20).
  int posenet_local_max_radius = 1;
  double posenet_nms_radius_px = 20.0;
  OpenPoseSettings openpose;  // model == OpenPose only
};

// "full_frame", "tiles_2x1", "person_crops": the scene file's names.
const char* cnn_tiling_name(CnnTiling tiling);

// $MVSKEL_MODELS_DIR if set, else $HOME/.cache/mvskel/models (where `make models` writes).
std::string default_models_dir();
// default_models_dir() + "/movenet-multipose.onnx" or "/posenet.onnx" (OpenPose: its settings' paths).
std::string default_model_path(CnnModel model);

// The `detector.cnn:` section of a scene file, strictly: keys are CnnSettings' field names
// (model: movenet | posenet | openpose; tiling: full_frame | tiles_2x1 | person_crops) and an
// `openpose:` map of OpenPoseSettings' fields (model: body_25 | coco, prototxt, caffemodel,
// input_size: [w, h], ...); an unknown key, wrong type or value out of range is an InputError at
// `file`:line:col. A null node gives defaults. `backend_model` is the model the detector's
// `backend:` names (movenet, posenet, openpose), if any: it is the default, and a different
// `model:` is an error. With the OpenPose model, both file paths are required (an error names
// `detector.cnn.openpose.prototxt` / `.caffemodel`); relative paths are made relative to the
// directory of `file`.
CnnSettings parse_cnn_settings(const YAML::Node& node, const std::string& file,
                               std::optional<CnnModel> backend_model = std::nullopt);
// The `tiling` of that section alone (CnnSettings' default when absent or null), with the same
// names and errors as parse_cnn_settings; the measurement model is chosen by it before a backend
// exists (DetectorSettings::calibration).
CnnTiling parse_cnn_tiling(const YAML::Node& node, const std::string& file);

}  // namespace mvskel::tracker::detector::cnn
