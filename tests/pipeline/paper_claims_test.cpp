// The paper's qualitative claims (section IV, Table I) on our simulated data, end to end through
// the real simulator, detector and fusion: the UKF's reprojection error on C0 is below MAF_30's
// and MAF_40's in every network; more cameras give a better 3D estimate; and one person keeps one
// id in the 4-camera network. The runs are short (CI).
//
// "Better with more cameras" is asserted on PCK@100, the share of all ground-truth joints
// estimated within 10 cm, which counts a joint not output as a miss. MPJPE cannot show it: it
// averages over the joints each method outputs, and more cameras output more of them, in harder
// poses at the edges of the views. Nor can the reprojection on C0: with one camera C0 reprojects
// the very joints it lifted, so their depth error is invisible there (`mvskel paper-table`
// prints all three).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "mvskel/pipeline/bench.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"

namespace mvskel::pipeline {
namespace {

struct NetworkRun {
  double ukf_px, maf30_px, maf40_px;
  double ukf_mm, ukf_pck100;
  std::int64_t switches;
  std::uint64_t tracks_created;
};

NetworkRun run_network(const std::string& file, double duration_s) {
  const sim::scene::Scene scene = sim::scene::load_scene(std::string(MVSKEL_SOURCE_DIR) + "/scenes/" + file);
  pipeline::BenchOptions opts;
  opts.duration_s = duration_s;
  opts.keep_samples = false;
  const pipeline::BenchResult r = pipeline::run_bench(scene, opts);
  const auto px = [&](const char* method) {
    return r.pose.find(method)->summary().overall.reprojection_px.mean();
  };
  const auto mot = r.tracking->summary();
  const auto ukf = r.pose.find(eval::metrics::kMethodUkf)->summary();
  const auto at_100mm = std::find(ukf.pck_thresholds_mm.begin(), ukf.pck_thresholds_mm.end(), 100.0);
  EXPECT_NE(at_100mm, ukf.pck_thresholds_mm.end()) << "PCK@100 mm is not among the thresholds";
  NetworkRun n{px(eval::metrics::kMethodUkf),
               px(eval::metrics::kMethodMaf30),
               px(eval::metrics::kMethodMaf40),
               ukf.overall.error_mm.mean(),
               ukf.overall.pck(static_cast<std::size_t>(at_100mm - ukf.pck_thresholds_mm.begin())),
               mot.switches,
               r.fusion_stats.tracks_created};
  std::printf("%s: UKF %.1f px %.1f mm PCK@100 %.1f %%, MAF_30 %.1f px, MAF_40 %.1f px, id switches %lld, tracks %llu\n",
              file.c_str(), n.ukf_px, n.ukf_mm, 100.0 * n.ukf_pck100, n.maf30_px, n.maf40_px,
              static_cast<long long>(n.switches), static_cast<unsigned long long>(n.tracks_created));
  return n;
}

}  // namespace

TEST(PaperClaims, UkfBeatsMovingAveragesMoreCamerasAreBetterAndOnePersonKeepsOneId) {
  const double duration_s = 4.0;
  const NetworkRun one = run_network("paper_1cam.yaml", duration_s);
  const NetworkRun two = run_network("paper_2cam.yaml", duration_s);
  const NetworkRun four = run_network("paper_4cam.yaml", duration_s);
  for (const NetworkRun* n : {&one, &two, &four}) {
    EXPECT_LT(n->ukf_px, n->maf30_px);
    EXPECT_LT(n->ukf_px, n->maf40_px);
  }
  EXPECT_GT(four.ukf_pck100, two.ukf_pck100);
  EXPECT_GT(two.ukf_pck100, one.ukf_pck100);
  EXPECT_EQ(four.switches, 0);
  EXPECT_EQ(four.tracks_created, 1u);
}

}  // namespace mvskel::pipeline
