#pragma once
// Runs Debian's gnuplot (package gnuplot-nox, installed by tools/install-deps.sh) on a script, as
// a child process: the report's plots (plot.hpp) are gnuplot scripts with their data inline, so
// a plot leaves no file behind but the one its script writes (`set output`).
//
// gnuplot is started with --default-settings, so no ~/.gnuplot or system gnuplotrc changes what a
// script draws: the same script gives the same PNG bytes on one machine, run after run.
#include <string>
#include <string_view>

namespace mvskel::eval::report::gnuplot {

// The program plots run: "gnuplot", found on the PATH.
inline constexpr const char* kProgram = "gnuplot";

// Runs `program` (looked up on the PATH when it has no '/') with `script` on its standard input
// and waits for it to end; what the script writes (its `set output` file) is the result.
// Throws std::runtime_error naming gnuplot when the program cannot be started (the message says
// to run tools/install-deps.sh), when it exits with a non-zero status or is killed (the message
// holds what it wrote to stderr), or when it runs longer than `timeout_s` (it is then killed).
// Warnings gnuplot prints while still succeeding are not errors.
void run(const std::string& script, const std::string& program = kProgram, double timeout_s = 120.0);

// `text` as a gnuplot string literal: single-quoted, where gnuplot expands no backslash
// sequences (gnuplot 5.4 manual, "Strings"); a quote is doubled, a line break becomes a space.
std::string quote(std::string_view text);

// `v` as the shortest decimal that reads back to the same double (std::to_chars, so the locale
// plays no part); NaN and infinities as "NaN", which the plots treat as missing.
std::string number(double v);

}  // namespace mvskel::eval::report::gnuplot
