// The `detector.cnn:` section for OpenPose: both model paths are required and must exist (errors
// name the field and the file), relative paths start at the scene file's folder, the model named
// by `backend:` cannot be contradicted, and the grouping settings are range-checked.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {
namespace fs = std::filesystem;

class OpenPoseSettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mvskel_openpose_settings_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "models");
    std::ofstream(dir_ / "models" / "pose_deploy.prototxt") << "name: \"x\"\n";
    std::ofstream(dir_ / "models" / "pose.caffemodel").flush();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string scene() const { return (dir_ / "scene.yaml").string(); }

  CnnSettings parse(const std::string& cnn_yaml, std::optional<CnnModel> backend = CnnModel::OpenPose) const {
    const YAML::Node root = YAML::Load("cnn:\n" + cnn_yaml);
    return parse_cnn_settings(root["cnn"], scene(), backend);
  }

  // The error message contains every one of `parts`.
  void expect_error(const std::string& cnn_yaml, std::initializer_list<std::string> parts,
                    std::optional<CnnModel> backend = CnnModel::OpenPose) const {
    try {
      parse(cnn_yaml, backend);
      FAIL() << "accepted:\n" << cnn_yaml;
    } catch (const core::InputError& e) {
      for (const std::string& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
};

const std::string kPaths = "  openpose:\n    prototxt: models/pose_deploy.prototxt\n    caffemodel: models/pose.caffemodel\n";

TEST_F(OpenPoseSettingsTest, RelativePathsStartAtTheSceneFilesFolder) {
  const CnnSettings s = parse(kPaths + "    model: coco\n    input_size: [432, 368]\n    upsample: 4\n");
  EXPECT_EQ(s.model, CnnModel::OpenPose);
  EXPECT_EQ(s.openpose.prototxt_path, (dir_ / "models" / "pose_deploy.prototxt").string());
  EXPECT_EQ(s.openpose.caffemodel_path, (dir_ / "models" / "pose.caffemodel").string());
  EXPECT_EQ(s.openpose.model, OpenPoseModel::Coco18);
  EXPECT_EQ(s.openpose.input_width, 432);
  EXPECT_EQ(s.openpose.input_height, 368);
  EXPECT_EQ(s.openpose.upsample, 4);
  EXPECT_EQ(parse("  max_people: 20\n" + kPaths).max_people, 20);  // no MoveNet limit for OpenPose
  // backend: cnn with model: openpose is the same thing.
  EXPECT_EQ(parse("  model: openpose\n" + kPaths, std::nullopt).model, CnnModel::OpenPose);
}

TEST_F(OpenPoseSettingsTest, OpenPoseWithoutModelPathsNamesTheFields) {
  try {
    parse_cnn_settings(YAML::Node(), scene(), CnnModel::OpenPose);
    FAIL() << "no cnn section accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, scene());
    EXPECT_NE(std::string(e.what()).find("detector.cnn.openpose: required"), std::string::npos) << e.what();
  }
  expect_error("  num_threads: 2\n", {"missing required key 'openpose'", "detector.cnn.openpose.prototxt"});
  expect_error("  openpose:\n    prototxt: models/pose_deploy.prototxt\n",
               {"scene.yaml:3:5", "missing required key 'caffemodel'", "detector.cnn.openpose.caffemodel"});
  expect_error("  openpose:\n    caffemodel: models/pose.caffemodel\n", {"detector.cnn.openpose.prototxt"});
}

TEST_F(OpenPoseSettingsTest, MissingFileNamesTheFieldAndTheResolvedPath) {
  expect_error("  openpose:\n    prototxt: models/pose_deploy.prototxt\n    caffemodel: models/absent.caffemodel\n",
               {"scene.yaml:4:17", "detector.cnn.openpose.caffemodel", (dir_ / "models" / "absent.caffemodel").string(),
                "relative paths start at the scene file's folder"});
}

TEST_F(OpenPoseSettingsTest, ContradictionsAndRangesAreErrors) {
  expect_error("  model: posenet\n", {"'posenet' contradicts detector.backend: openpose"});
  expect_error(kPaths, {"detector.cnn.openpose", "only for the OpenPose model"}, CnnModel::MoveNetMultiPose);
  expect_error(kPaths + "    model: body_135\n", {"detector.cnn.openpose.model", "body_135"});
  expect_error(kPaths + "    input_size: [650, 368]\n", {"multiples of 16"});
  expect_error(kPaths + "    upsample: 9\n", {"detector.cnn.openpose.upsample"});
  expect_error(kPaths + "    paf_min_above: 1.0\n", {"detector.cnn.openpose.paf_min_above"});
  expect_error(kPaths + "    nms: 0.1\n", {"unknown key 'nms'"});
  expect_error("  max_people: 7\n", {"detector.cnn.max_people", "at most 6 for posenet"}, CnnModel::PoseNet);
}

TEST_F(OpenPoseSettingsTest, OtherModelsStillNeedNoOpenPoseSection) {
  EXPECT_EQ(parse("  model: posenet\n", std::nullopt).model, CnnModel::PoseNet);
  EXPECT_EQ(parse_cnn_settings(YAML::Node(), scene(), CnnModel::PoseNet).model, CnnModel::PoseNet);
  EXPECT_EQ(parse_cnn_settings(YAML::Node(), scene()).model, CnnModel::MoveNetMultiPose);
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
