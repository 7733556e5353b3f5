#pragma once
// Report plots drawn with OpenCV only (no plotting library): line plot, scatter, track ids over
// time, grouped bar chart. Axes with "nice" ticks (1, 2, 5 x 10^k), labels, title and legend via
// cv::putText. Output is a BGR CV_8UC3 image of exactly the requested size and a pure function
// of the input (same data -> same pixels -> same PNG bytes through core::io::write_png).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "mvskel/eval/metrics/mot.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"

namespace mvskel::eval::report {

struct PlotStyle {
  int width_px = 960;
  int height_px = 540;
  std::string title;
  std::string x_label;
  std::string y_label;
  // Axis ranges; unset: from the data, padded to the enclosing ticks.
  std::optional<double> x_min, x_max, y_min, y_max;
  bool legend = true;
};

// One named data series. NaN y values break a line (and are skipped by the scatter).
struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
};

// zlib level of the plots' PNG files (core::io::write_png): flat colours compress well, and a plot
// is encoded once.
inline constexpr int kPlotPngCompression = 6;

// The colour the plots give series i (a fixed ten-colour palette, BGR; repeats after ten).
cv::Scalar series_colour(std::size_t i);

// Lines through each series' points in x order as given (e.g. error over time per joint).
cv::Mat line_plot(const std::vector<Series>& series, const PlotStyle& style);
// Dots (e.g. error vs distance to the nearest camera).
cv::Mat scatter_plot(const std::vector<Series>& series, const PlotStyle& style, int dot_radius_px = 2);

// A stretch of time during which a track existed, coloured by the GT person it was paired with
// (truth_id -1: paired with nobody, a false positive; drawn grey).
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
// One row per track id (sorted), segments coloured by GT id (series_colour of the GT id's rank),
// legend naming the GT persons.
cv::Mat track_timeline(const std::vector<TrackSpan>& spans, const PlotStyle& style);

// Grouped bars: one group per category (e.g. joint), one bar per series (e.g. method) with an
// optional error bar (+- errors[i], e.g. one std). values and errors are indexed by category.
struct BarSeries {
  std::string label;
  std::vector<double> values;
  std::vector<double> errors;  // empty: no error bars
};
cv::Mat bar_chart(const std::vector<std::string>& categories, const std::vector<BarSeries>& series,
                  const PlotStyle& style);

// Tick positions covering [lo, hi] with about `target` steps of 1, 2 or 5 x 10^k (Heckbert 1990).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace mvskel::eval::report
