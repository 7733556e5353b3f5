// libFuzzer target: motion clips through assimp (sim/humans/motion.hpp, load_motion_clip) on an
// arbitrary .bvh file, the format of the shipped CMU clips. Seeds: the head (hierarchy and first
// frames) of each BVH file of assimp-testmodels (fuzz/make_seeds.sh cuts them).
#include "fuzz_support.hpp"
#include "mvskel/sim/humans/motion.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = mvskel::fuzz::scratch_dir() / "clip.bvh";
  mvskel::fuzz::write_bytes(file, std::string_view(reinterpret_cast<const char*>(data), size));
  mvskel::fuzz::expect_only_input_errors([&] { mvskel::sim::humans::load_motion_clip(file); });
  return 0;
}
