// libFuzzer target: the detections and tracks JSON-lines readers (core/io/jsonl.hpp), through the
// file path the commands use (LineReader and its line limit included). The input's first byte
// picks the kind (even: detections, odd: tracks), the rest is the file. Beyond "only InputError",
// every line a reader accepts must read back from its own writer's output to the same line:
// format(parse(format(parse(x)))) == format(parse(x)), the readers' and writers' documented
// round trip (docs/formats.md). Seeds: fuzz/seeds/jsonl/ (lines `mvskel detect` and `fuse` wrote).
#include "fuzz_support.hpp"
#include "mvskel/core/io/jsonl.hpp"

namespace {
namespace io = mvskel::core::io;

void expect_round_trip(const std::string& once, const std::string& twice) {
  if (once == twice) return;
  std::fprintf(stderr, "fuzz: a line read back differently from how it was written:\n%s\n%s\n", once.c_str(), twice.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::filesystem::path file = mvskel::fuzz::scratch_dir() / "lines.jsonl";
  mvskel::fuzz::write_bytes(file, std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1));
  const mvskel::core::SourceMark again{"rewritten", 1, 0};
  mvskel::fuzz::expect_only_input_errors([&] {
    if (data[0] % 2 == 0) {
      io::for_each_detection(file, [&](mvskel::core::Detection&& d, const mvskel::core::SourceMark&) {
        const std::string once = io::format_detection_line(d);
        expect_round_trip(once, io::format_detection_line(io::parse_detection_line(once, again)));
      });
    } else {
      for (const io::TrackFrame& f : io::read_tracks(file)) {
        const std::string once = io::format_track_line(f);
        expect_round_trip(once, io::format_track_line(io::parse_track_line(once, again)));
      }
    }
  });
  return 0;
}
