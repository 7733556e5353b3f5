// libFuzzer target: the scene loader (sim/scene/scene_loader.hpp) on arbitrary YAML text. Relative
// paths resolve against the shipped scenes/ folder, so mutants of the shipped scenes reach the rig
// maps and clips they name. Seeds: scenes/*.yaml, tests/fixtures/scenes/*.yaml.
#include "fuzz_support.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mvskel::fuzz::expect_only_input_errors(
      [&] { mvskel::sim::scene::parse_scene(text, "fuzz_scene.yaml", MVSKEL_SOURCE_DIR "/scenes"); });
  return 0;
}
