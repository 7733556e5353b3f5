// The paper's qualitative claims (section IV, Table I) on our simulated data, end to end through
// the real simulator, detector and fusion: the UKF's reprojection error on C0 is below MAF_30's
// and MAF_40's in every network; more cameras give a lower error (asserted on the 3D error,
// MPJPE: the reprojection on C0 cannot show it, since with one camera C0 reprojects the very
// joints it lifted, so their depth error is invisible there; `mvskel paper-table` prints both);
// and one person keeps one id in the 4-camera network. The runs are short (CI).
#include <gtest/gtest.h>

#include <map>

#include "mvskel/pipeline/bench.hpp"
#include "mvskel/sim/scene_loader.hpp"

namespace mvskel {
namespace {

struct NetworkRun {
  double ukf_px, maf30_px, maf40_px;
  double ukf_mm;
  std::int64_t switches;
  std::uint64_t tracks_created;
};

NetworkRun run_network(const std::string& file, double duration_s) {
  const sim::Scene scene = sim::load_scene(std::string(MVSKEL_SOURCE_DIR) + "/scenes/" + file);
  pipeline::BenchOptions opts;
  opts.duration_s = duration_s;
  opts.keep_samples = false;
  const pipeline::BenchResult r = pipeline::run_bench(scene, opts);
  const auto px = [&](const char* method) {
    return r.pose.find(method)->summary().overall.reprojection_px.mean();
  };
  const auto mot = r.tracking->summary();
  NetworkRun n{px(eval::kMethodUkf), px(eval::kMethodMaf30), px(eval::kMethodMaf40),
               r.pose.find(eval::kMethodUkf)->summary().overall.error_mm.mean(), mot.switches,
               r.fusion_stats.tracks_created};
  std::printf("%s: UKF %.1f px %.1f mm, MAF_30 %.1f px, MAF_40 %.1f px, id switches %lld, tracks %llu\n",
              file.c_str(), n.ukf_px, n.ukf_mm, n.maf30_px, n.maf40_px, static_cast<long long>(n.switches),
              static_cast<unsigned long long>(n.tracks_created));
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
  EXPECT_LT(four.ukf_mm, two.ukf_mm);
  EXPECT_LT(two.ukf_mm, one.ukf_mm);
  EXPECT_EQ(four.switches, 0);
  EXPECT_EQ(four.tracks_created, 1u);
}

}  // namespace mvskel
