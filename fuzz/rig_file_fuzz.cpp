// libFuzzer target: the rig-file reader (core/io/rig_file.hpp, OpenCV FileStorage YAML) on an
// arbitrary file. Seeds: the rig files a render writes (fuzz/seeds/rig_file/).
#include "fuzz_support.hpp"
#include "mvskel/core/io/rig_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = mvskel::fuzz::scratch_dir() / "rig.yaml";
  mvskel::fuzz::write_bytes(file, std::string_view(reinterpret_cast<const char*>(data), size));
  mvskel::fuzz::expect_only_input_errors([&] { mvskel::core::io::read_rig_file(file); });
  return 0;
}
