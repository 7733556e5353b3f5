#pragma once
// What the libFuzzer targets share: the input as a file (the readers under test take paths, as the
// program's commands do), and the one outcome a reader may have besides success.
//
// A reader may refuse an input only with core::InputError (docs/design.md, "Errors"). Anything
// else escaping it (a std::logic_error, a parser's own exception, a runtime_error for a file
// the harness wrote itself), and anything AddressSanitizer or UBSan see, ends the target with
// abort(): libFuzzer reports it as a crash and keeps the input.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "mvskel/core/error.hpp"

namespace mvskel::fuzz {

// A folder of this process's own (several fuzzers may run at once), made once.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / ("mvskel_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes `bytes` to `file` whole; a failure is the machine's (abort: the run is not valid).
inline void write_bytes(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", file.c_str());
    std::abort();
  }
}

// Runs `read`; an InputError is an accepted outcome, any other exception a finding.
template <class F>
void expect_only_input_errors(F&& read) {
  try {
    read();
  } catch (const core::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception other than InputError escaped the reader: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-standard exception escaped the reader\n");
    std::abort();
  }
}

}  // namespace mvskel::fuzz
