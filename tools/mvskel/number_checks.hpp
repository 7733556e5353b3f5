#pragma once
// Checks for numeric command-line options whose errors name the value the way the scene loader
// does ("--duration: must be > 0, got -1"); CLI11's PositiveNumber prints its range as
// "0.000000 to 1.79769e+308".
#include <CLI/CLI.hpp>

namespace mvskel::cli {

CLI::Validator positive_number();      // a finite number > 0
CLI::Validator non_negative_number();  // a finite number >= 0

}  // namespace mvskel::cli
