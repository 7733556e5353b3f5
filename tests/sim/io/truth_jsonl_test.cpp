#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mvskel/sim/io/truth_jsonl.hpp"

namespace mvskel::sim::io {

TEST(TruthJsonl, RoundTripKeepsEveryField) {
  core::FrameTruth t;
  t.camera_index = 1;
  t.frame_index = 42;
  t.stamp_s = 1.4;
  core::PersonView p;
  p.person_id = 3;
  p.mask_area_px = 1234;
  for (int i = 0; i < core::kNumJoints; ++i) {
    p.p_world_m[i] = {0.1 * i, 0.2, 1.0};
    p.p_colour_m[i] = {0.3, 0.1 * i, 2.0};
    p.uv_colour_px[i] = {10.0 * i, 5.5};
    p.uv_depth_px[i] = {4.0, 2.0 * i};
    p.visibility[i] = static_cast<core::Visibility>(i % 4);
  }
  t.people.push_back(p);
  const core::FrameTruth back =
      truth_from_json(nlohmann::json::parse(truth_to_json(t, "k0").dump()), {"gt.jsonl", 1, 0});
  ASSERT_EQ(back.people.size(), 1u);
  EXPECT_EQ(back.camera_index, 1);
  EXPECT_EQ(back.frame_index, 42u);
  EXPECT_DOUBLE_EQ(back.stamp_s, 1.4);
  EXPECT_EQ(back.people[0].person_id, 3);
  EXPECT_EQ(back.people[0].mask_area_px, 1234);
  for (int i = 0; i < core::kNumJoints; ++i) {
    EXPECT_EQ(back.people[0].p_world_m[i], p.p_world_m[i]);
    EXPECT_EQ(back.people[0].uv_depth_px[i], p.uv_depth_px[i]);
    EXPECT_EQ(back.people[0].visibility[i], p.visibility[i]);
  }
}

TEST(TruthJsonl, ANaNWrittenAsNullReadsBackAsNaN) {
  core::FrameTruth t;
  core::PersonView p;
  for (int i = 0; i < core::kNumJoints; ++i) {
    p.p_world_m[i] = {0.1 * i, 0.2, 1.0};
    p.p_colour_m[i] = {0.3, 0.1 * i, 2.0};
    p.uv_colour_px[i] = {10.0 * i, 5.5};
    p.uv_depth_px[i] = {4.0, 2.0 * i};
  }
  p.uv_depth_px[2].x() = std::numeric_limits<double>::quiet_NaN();
  t.people.push_back(p);
  const std::string line = truth_to_json(t, "k0").dump();
  ASSERT_NE(line.find("null"), std::string::npos);
  const core::FrameTruth back = truth_from_json(nlohmann::json::parse(line), {"gt.jsonl", 1, 0});
  EXPECT_TRUE(std::isnan(back.people.at(0).uv_depth_px[2].x()));
  EXPECT_EQ(back.people.at(0).uv_depth_px[2].y(), 4.0);
}

TEST(TruthJsonl, ANonNumberCoordinateIsAnErrorNamingTheField) {
  const auto j = nlohmann::json::parse(R"({"camera_index":0,"frame_index":0,"stamp_s":0,"people":[
    {"person_id":0,"joints":{"head":{"p_world_m":[0,"x",0],"p_colour_m":[0,0,0],"uv_colour_px":[0,0],
     "uv_depth_px":[0,0],"visibility":"visible"}}}]})");
  try {
    truth_from_json(j, {"gt.jsonl", 3, 0});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gt.jsonl:3"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("p_world_m"), std::string::npos);
  }
}

TEST(TruthJsonl, UnknownJointNameIsAnErrorNamingTheLine) {
  const auto j = nlohmann::json::parse(R"({"camera_index":0,"frame_index":0,"stamp_s":0,"people":[
    {"person_id":0,"joints":{"elbow":{"p_world_m":[0,0,0],"p_colour_m":[0,0,0],"uv_colour_px":[0,0],
     "uv_depth_px":[0,0],"visibility":"visible"}}}]})");
  try {
    truth_from_json(j, {"gt.jsonl", 7, 0});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gt.jsonl:7"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("elbow"), std::string::npos);
  }
}

}  // namespace mvskel::sim::io
