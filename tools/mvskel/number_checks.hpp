#pragma once
// Checks for numeric command-line options whose errors name the value the way the scene loader
// does ("--duration: must be > 0, got -1"); CLI11's PositiveNumber prints its range as
// "0.000000 to 1.79769e+308". A value a check refuses is a parse error: one line, exit code 2.
#include <CLI/CLI.hpp>

namespace mvskel::cli {

CLI::Validator positive_number();      // a finite number > 0
CLI::Validator non_negative_number();  // a finite number >= 0
// A finite number in (0, max] / [0, max]; `why` says where the bound comes from ("the scene
// format's limit").
CLI::Validator positive_at_most(double max, const char* why);
CLI::Validator non_negative_at_most(double max, const char* why);
// A scene duration override (--duration): (0, sim::scene::kMaxSceneDuration_s], the bound the
// scene file's own duration_s has, so no path simulates more than a scene may.
CLI::Validator scene_duration();
// A finite number, any sign (a coordinate, a time).
CLI::Validator finite_number();

}  // namespace mvskel::cli
