#pragma once
// Helpers for the scene tests: parse a scene text against the fixtures folder, and catch the error.
#include <string>

#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"

namespace mvskel::sim::scene::test {

inline std::filesystem::path fixtures_dir() { return std::filesystem::path(MVSKEL_FIXTURES_DIR) / "scenes"; }

// Relative paths in `text` resolve against tests/fixtures/scenes/ (rigs/test_rig.yaml exists there).
inline Scene parse(const std::string& text) { return parse_scene(text, "scene.yaml", fixtures_dir()); }

struct Failure {
  bool thrown = false;
  core::SourceMark where;
  std::string message;  // without the position
  std::string what;     // the one line the CLI prints
};

inline Failure failure_of(const std::string& text) {
  Failure f;
  try {
    parse(text);
  } catch (const core::InputError& e) {
    f.thrown = true;
    f.where = e.where();
    f.message = e.message();
    f.what = e.what();
  }
  return f;
}

// A camera block that is valid in the default 6 x 6 x 3 m room.
inline const char* kCamera =
    "cameras:\n"
    "  - name: C0\n"
    "    pose: {position: [-2, -2, 2], look_at: [0, 0, 1]}\n";

}  // namespace mvskel::sim::scene::test
