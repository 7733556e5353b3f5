#pragma once
// The report's PNG figures (the Markdown report, the README, a sweep's plots), drawn by Debian's
// gnuplot (its pngcairo terminal; tools/install-deps.sh installs gnuplot-nox and the DejaVu fonts):
// a line plot, a scatter plot, the track ids over time and a grouped bar chart. Each function
// writes one PNG file of exactly the requested size, atomically (core/io/atomic_file.hpp), in a
// fixed font, so the same data give the same PNG bytes run after run on one machine.
//
// Every series has a colour of its own (series_colour) and, past the palette's size, a dash
// pattern of its own too, so no two series look alike. NaN values are missing data: a line is
// broken there, and a scatter or bar chart leaves them out.
//
// Failures: gnuplot missing, failing or hanging is a std::runtime_error naming gnuplot (missing:
// the message says to run tools/install-deps.sh); a file that cannot be written is the
// core::InputError of core/io/atomic_file.hpp; a size that is not positive a std::logic_error.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mvskel/eval/metrics/mot.hpp"

namespace mvskel::eval::report {

struct PlotStyle {
  int width_px = 960;
  int height_px = 540;
  std::string title;
  std::string x_label;
  std::string y_label;
  // Axis ranges; unset: gnuplot's autoscale, extended to the enclosing ticks. An error axis sets
  // y_min = 0, so it never runs below zero.
  std::optional<double> x_min, x_max, y_min, y_max;
  bool legend = true;
};

// One named data series. A NaN y breaks a line (and is skipped by the scatter).
struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
};

// How many distinct colours series_colour has before the dash patterns start.
std::size_t palette_size();
// Series i's colour as "#rrggbb". Input: any index; past palette_size() the colours repeat, with
// another dash pattern (lines) or point shape (scatter).
std::string series_colour(std::size_t i);
// The colour of a track paired with no ground-truth person (a false positive), "#rrggbb".
std::string unpaired_colour();

// Lines through each series' points in the order given (e.g. error over time per joint).
void write_line_plot(const std::filesystem::path& png, const std::vector<Series>& series, const PlotStyle& style);
// Dots of `point_size` (gnuplot's unit: 1 is its default point) (e.g. error vs distance to the
// nearest camera).
void write_scatter_plot(const std::filesystem::path& png, const std::vector<Series>& series, const PlotStyle& style,
                        double point_size = 0.3);

// A stretch of time during which a track existed, coloured by the GT person it was paired with
// (truth_id -1: paired with nobody, a false positive).
struct TrackSpan {
  int track_id = -1;
  int truth_id = -1;
  double begin_s = 0.0;
  double end_s = 0.0;
};
// From MOT events: consecutive frames of one track with the same pairing become one span;
// stamp_of_frame[f] is frame f's time (frames outside it are ignored). A span runs from its first
// frame's stamp to the next frame's stamp after its last (one period more at the end), so spans
// of consecutive frames abut and a single frame stays visible.
std::vector<TrackSpan> track_spans(const std::vector<metrics::MotEvent>& events,
                                   const std::vector<double>& stamp_of_frame);
// Swim lanes: one row per track id (increasing downwards), its spans as bars coloured by GT
// person (series_colour of the GT id's rank among the GT ids present; unpaired_colour for none),
// a legend naming the GT persons.
void write_track_timeline(const std::filesystem::path& png, const std::vector<TrackSpan>& spans,
                          const PlotStyle& style);

// Grouped bars: one group per category (e.g. joint), one bar per series (e.g. method) with an
// optional error bar (+- errors[i], e.g. one std). values and errors are indexed by category; a
// NaN value has no bar. The value axis starts at 0 unless style.y_min says otherwise, so an error
// bar reaching below zero is cut at the axis.
struct BarSeries {
  std::string label;
  std::vector<double> values;
  std::vector<double> errors;  // empty: no error bars
};
void write_bar_chart(const std::filesystem::path& png, const std::vector<std::string>& categories,
                     const std::vector<BarSeries>& series, const PlotStyle& style);

}  // namespace mvskel::eval::report
