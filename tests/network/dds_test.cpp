// The DDS layer on loopback: discovery, typed write and take, a multi-megabyte image, waking a
// wait set. Each test joins a domain of its own (tests/support/dds_domain.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mvskel/network/convert.hpp"
#include "mvskel/network/dds.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/topics.hpp"
#include "support/dds_domain.hpp"

namespace mvskel::network {
namespace {

using namespace std::chrono_literals;

// Polls `done` until it holds or `limit` passes.
template <class F>
bool eventually(F done, std::chrono::milliseconds limit = 10s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return done();
}

TEST(Dds, TwoParticipantsOnLoopbackFindEachOtherAndExchangeSamples) {
  const DomainSettings domain{test::dds_domain_for(test::kSlotDdsPubSub), true};
  Participant a(domain), b(domain);
  Writer<msg::SkeletonArray> writer(a, topics::skeletons("C0"), topics::stream_qos());
  Reader<msg::SkeletonArray> reader(b, topics::skeletons("C0"), topics::stream_qos());
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1 && reader.matched_writers() == 1; }));
  SkeletonArrayOut out;
  core::Detection d;
  d.camera_name = "C0";
  d.camera_index = 0;
  for (int k = 0; k < 50; ++k) {
    d.frame_index = static_cast<std::uint64_t>(k);
    d.stamp_s = k / 30.0;
    d.skeletons.resize(static_cast<std::size_t>(k % 3));
    writer.write(out.build(d, 0.0));
  }
  std::vector<core::Detection> got;
  ASSERT_TRUE(eventually([&] {
    reader.take([&](const msg::SkeletonArray& m) { got.push_back(detection_of(m, reader.topic())); });
    return got.size() == 50;
  }));
  for (int k = 0; k < 50; ++k) {  // reliable: all of them, in order
    EXPECT_EQ(got[k].frame_index, static_cast<std::uint64_t>(k));
    EXPECT_EQ(got[k].stamp_s, k / 30.0);
    EXPECT_EQ(got[k].skeletons.size(), static_cast<std::size_t>(k % 3));
  }
}

TEST(Dds, AFullHdDepthImageArrivesWhole) {
  const DomainSettings domain{test::dds_domain_for(test::kSlotDdsLargeImage), true};
  Participant a(domain), b(domain);
  Writer<msg::Image> writer(a, topics::depth_image("C1"), topics::image_qos());
  Reader<msg::Image> reader(b, topics::depth_image("C1"), topics::image_qos());
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  cv::Mat depth(1080, 1920, CV_32FC1);  // 8.3 MB
  cv::randu(depth, 0.5f, 4.5f);
  ImageOut out;
  writer.write(out.build(depth, 2.5, "C1_color_optical_frame"));
  cv::Mat got;
  double stamp = 0.0;
  ASSERT_TRUE(eventually([&] {
    reader.take([&](const msg::Image& m) {
      got = image_of(m, reader.topic());
      stamp = seconds(m.header.stamp);
    });
    return !got.empty();
  }));
  EXPECT_EQ(stamp, 2.5);
  EXPECT_EQ(cv::countNonZero(got != depth), 0);
}

TEST(Dds, AWaitSetWakesOnDataAndOnWake) {
  const DomainSettings domain{test::dds_domain_for(test::kSlotDdsWaitSet), true};
  Participant a(domain), b(domain);
  Writer<msg::NodeStatus> writer(a, topics::kStatus, topics::status_qos());
  Reader<msg::NodeStatus> reader(b, topics::kStatus, topics::status_qos());
  WaitSet ws(b);
  ws.attach(reader);
  EXPECT_FALSE(ws.wait(50ms));
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  msg::NodeStatus s{};
  static char node[] = "n", role[] = "camera", empty[] = "";
  s.node = node;
  s.role = role;
  s.camera = s.rig = s.detail = s.header.frame_id = empty;
  s.state = 1;
  writer.write(s);
  EXPECT_TRUE(ws.wait(5s));
  int states = 0;
  reader.take([&](const msg::NodeStatus& m) { states += m.state; });
  EXPECT_EQ(states, 1);
  std::thread waker([&] {
    std::this_thread::sleep_for(50ms);
    ws.wake();
  });
  const auto t0 = std::chrono::steady_clock::now();
  ws.wait(10s);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  waker.join();
}

TEST(Topics, NamesFollowRos2AndBadCameraNamesAreRefused) {
  EXPECT_EQ(topics::colour_image("C0"), "rt/C0/color/image_raw");
  EXPECT_EQ(topics::skeletons("left_1"), "rt/mvskel/left_1/skeletons");
  EXPECT_NO_THROW(topics::check_camera_name("kinect_b"));
  EXPECT_THROW(topics::check_camera_name("0cam"), core::InputError);
  EXPECT_THROW(topics::check_camera_name("cam one"), core::InputError);
  EXPECT_THROW(topics::check_camera_name(""), core::InputError);
}

}  // namespace
}  // namespace mvskel::network
