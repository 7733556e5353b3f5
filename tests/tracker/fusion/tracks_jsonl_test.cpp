// The fusion's output written as JSON lines reads back to the same tracks, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>

#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"
#include "support/synthetic.hpp"

namespace mvskel::tracker::fusion {
namespace {

namespace fs = std::filesystem;

std::vector<core::Detection> two_camera_walker() {
  test::synthetic::Walker p;
  p.velocity_mps = {0.5, 0.1};
  p.joint_valid = [](core::Joint j, double) { return j != core::Joint::LAnkle; };
  test::synthetic::Options o;
  o.duration_s = 0.5;
  o.false_positives_per_frame = 0.0;
  return test::synthetic::generate(test::synthetic::ring_rig(2), {p}, o);
}

TEST(TrackJsonl, RoundTripOfFusionOutputIsByteIdentical) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Fusion fusion(rig, FusionSettings{});
  std::vector<core::io::TrackFrame> frames;
  fusion.set_hooks({nullptr, [&](const FusionUpdate& u) {
                      frames.push_back({u.detection->stamp_s, u.detection->camera_index, u.detection->frame_index,
                                        fusion.tracks_at(u.detection->stamp_s)});
                    }});
  for (const core::Detection& d : two_camera_walker()) fusion.push(d);
  fusion.flush();
  ASSERT_GT(frames.size(), 10u);
  const fs::path dir = fs::path(MVSKEL_BINARY_DIR) / "test_tmp" / "tracks";
  fs::remove_all(dir);
  fs::create_directories(dir);
  core::io::write_tracks(dir / "t.jsonl", frames);
  const auto back = core::io::read_tracks(dir / "t.jsonl");
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(core::io::format_track_line(back[i]), core::io::format_track_line(frames[i]));
    ASSERT_EQ(back[i].tracks.size(), frames[i].tracks.size());
    for (std::size_t k = 0; k < frames[i].tracks.size(); ++k) {
      EXPECT_EQ(back[i].tracks[k].joints[0].cov_p_m2, frames[i].tracks[k].joints[0].cov_p_m2);
      EXPECT_EQ(back[i].tracks[k].baselines.size(), 2u);
    }
  }
  EXPECT_NE(core::io::format_track_line(frames.back()).find("\"maf30\""), std::string::npos);
  EXPECT_EQ(core::io::format_track_line(frames.back()).find("l_ankle"), std::string::npos)
      << "never-seen joint written";
}

}  // namespace
}  // namespace mvskel::tracker::fusion
