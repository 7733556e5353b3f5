// libFuzzer target: the iai_kinect2 calibration reader (core/io/iai_kinect2.hpp). A calibration
// is four files; the input's first byte picks which one (mod 4: calib_color, calib_ir, calib_pose,
// calib_depth) and the rest is its text, the other three are the shipped unit's
// (tests/fixtures/iai_kinect2/001530565347). Seeds: each shipped file after its selector byte.
#include <array>

#include "fuzz_support.hpp"
#include "mvskel/core/io/iai_kinect2.hpp"

namespace {
namespace fs = std::filesystem;
constexpr std::array<const char*, 4> kFiles{"calib_color.yaml", "calib_ir.yaml", "calib_pose.yaml", "calib_depth.yaml"};
const fs::path kUnit = MVSKEL_SOURCE_DIR "/tests/fixtures/iai_kinect2/001530565347";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const fs::path dir = mvskel::fuzz::scratch_dir() / "unit";
  fs::create_directories(dir);
  const std::size_t which = data[0] % kFiles.size();
  for (std::size_t i = 0; i < kFiles.size(); ++i)
    if (i != which) fs::copy_file(kUnit / kFiles[i], dir / kFiles[i], fs::copy_options::overwrite_existing);
  mvskel::fuzz::write_bytes(dir / kFiles[which], std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1));
  mvskel::fuzz::expect_only_input_errors([&] { mvskel::core::io::read_iai_kinect2(dir); });
  return 0;
}
