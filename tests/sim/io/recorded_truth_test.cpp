// RecordedTruthReader: the ground truth of a rendered folder, in step with frames.jsonl, with the
// colour label images.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <opencv2/core.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/sim/io/recorder.hpp"

namespace mvskel::sim::io {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

SimulatedCapture capture(int camera, std::uint64_t frame) {
  SimulatedCapture c;
  c.frame.camera_index = c.truth.camera_index = camera;
  c.frame.frame_index = c.truth.frame_index = frame;
  c.frame.stamp_s = 0.033 * static_cast<double>(frame);
  c.frame.colour_stamp_s = c.truth.stamp_s = c.frame.stamp_s + 0.002;
  c.frame.colour_bgr = cv::Mat(54, 96, CV_8UC3, cv::Scalar(1, 2, 3));
  c.frame.depth_m = cv::Mat(42, 51, CV_32FC1, cv::Scalar(2.0));
  c.frame.registered_depth_m = cv::Mat(54, 96, CV_32FC1, cv::Scalar(2.0));
  core::PersonView p;
  p.person_id = 4;
  // Eigen leaves default-constructed vectors uninitialised; the JSON writer writes NaN as null.
  p.p_world_m.fill(Eigen::Vector3d::Zero());
  p.p_colour_m.fill(Eigen::Vector3d::Ones());
  p.uv_colour_px.fill(Eigen::Vector2d::Zero());
  p.uv_depth_px.fill(Eigen::Vector2d::Zero());
  p.uv_colour_px[0] = {10.5, 20.25};
  c.truth.people.push_back(p);
  c.truth.instance_colour = cv::Mat::zeros(54, 96, CV_16UC1);
  c.truth.instance_colour.at<std::uint16_t>(5, 7) = static_cast<std::uint16_t>(p.person_id + 1);
  c.truth.part_colour = cv::Mat::zeros(54, 96, CV_8UC1);
  c.truth.part_colour.at<std::uint8_t>(5, 7) = 3;
  return c;
}

// What `f` throws as an InputError, or "no error".
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

class RecordedTruth : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mvskel_recorded_truth_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    Recorder rec(dir_, {"k0", "k1"}, {});
    rec.write(capture(0, 0));
    rec.write(capture(1, 0));
    rec.write(capture(0, 1));
    rec.finish();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RecordedTruth, ReadsEachCapturesTruthWithItsLabelImages) {
  const auto entries = read_frame_index(dir_);
  ASSERT_EQ(entries.size(), 3u);
  RecordedTruthReader reader(dir_);
  for (const auto& e : entries) {
    const core::FrameTruth t = reader.next(e);
    EXPECT_EQ(t.camera_index, e.camera_index);
    EXPECT_EQ(t.frame_index, e.frame_index);
    EXPECT_EQ(t.stamp_s, e.colour_stamp_s);
    ASSERT_EQ(t.people.size(), 1u);
    EXPECT_EQ(t.people[0].uv_colour_px[0], Eigen::Vector2d(10.5, 20.25));
    ASSERT_EQ(t.instance_colour.type(), CV_16UC1);
    ASSERT_EQ(t.part_colour.type(), CV_8UC1);
    EXPECT_EQ(t.instance_colour.at<std::uint16_t>(5, 7), 5);
    EXPECT_EQ(t.part_colour.at<std::uint8_t>(5, 7), 3);
  }
  EXPECT_THROW(reader.next(entries.back()), core::InputError) << "no line left";
}

TEST_F(RecordedTruth, AnEntryOutOfStepIsAnErrorNamingTheTruthLine) {
  const auto entries = read_frame_index(dir_);
  RecordedTruthReader reader(dir_);
  try {
    reader.next(entries[1]);  // the file's first line is entries[0]'s
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ground_truth.jsonl:1"));
    EXPECT_THAT(e.what(), HasSubstr("same order"));
  }
}

// The readers of a rendered folder are as strict as the JSON-lines readers: a line past its limit
// (a corrupt file cannot take the memory) or a key given twice is an error at file:line.
TEST_F(RecordedTruth, ALineTooLongOrAKeyGivenTwiceIsAnErrorNamingTheLine) {
  const auto append = [](const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::app) << text; };
  {
    const std::string line = std::string(kMaxFrameIndexLineBytes + 1, ' ') + "{}\n";
    append(dir_ / "frames.jsonl", line);
    const std::string e = error_of([&] { read_frame_index(dir_); });
    EXPECT_THAT(e, HasSubstr("frames.jsonl:4")) << e;
  }
  SetUp();
  append(dir_ / "frames.jsonl", "{\"camera_index\": 0, \"camera_index\": 1}\n");
  const std::string e = error_of([&] { read_frame_index(dir_); });
  EXPECT_THAT(e, HasSubstr("frames.jsonl:4")) << e;
  EXPECT_THAT(e, HasSubstr("'camera_index' appears twice")) << e;

  SetUp();
  std::string truth = core::io::read_file(dir_ / "ground_truth.jsonl").value();
  const std::size_t brace = truth.find('{');
  truth.insert(brace + 1, "\"camera_index\": 0, ");
  core::io::write_file_atomic(dir_ / "ground_truth.jsonl", truth);
  const auto entries = read_frame_index(dir_);
  RecordedTruthReader reader(dir_);
  const std::string t = error_of([&] { reader.next(entries[0]); });
  EXPECT_THAT(t, HasSubstr("ground_truth.jsonl:1")) << t;
  EXPECT_THAT(t, HasSubstr("appears twice")) << t;
}

TEST_F(RecordedTruth, AMissingLabelImageIsAnErrorNamingIt) {
  const auto entries = read_frame_index(dir_);
  fs::remove(entries[0].colour_part);
  RecordedTruthReader reader(dir_);
  try {
    reader.next(entries[0]);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(entries[0].colour_part.string()));
  }
}

TEST_F(RecordedTruth, ALabelImageOfTheWrongTypeIsAnError) {
  const auto entries = read_frame_index(dir_);
  fs::copy_file(entries[0].colour_part, entries[0].colour_instance, fs::copy_options::overwrite_existing);  // 8-bit
  RecordedTruthReader reader(dir_);
  try {
    reader.next(entries[0]);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("CV_16UC1"));
  }
}

}  // namespace
}  // namespace mvskel::sim::io
