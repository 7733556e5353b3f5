#pragma once
// The shared frame of every plot: margins, axes with ticks and labels, title, legend (plot.hpp).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mvskel/eval/report/plot.hpp"

namespace mvskel::eval::report::plotting {

// A plot area mapping data coordinates to pixels.
struct Canvas {
  cv::Mat image;          // CV_8UC3, white
  cv::Rect area;          // the data rectangle in pixels
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;

  cv::Point2d to_px(double x, double y) const;
  cv::Point to_px_int(double x, double y) const;
};

// Data bounds (NaN-free) over all series, or a unit range when there is none.
struct Bounds {
  double x_lo, x_hi, y_lo, y_hi;
};
Bounds series_bounds(const std::vector<Series>& series);

// Sets up the canvas: white image, ranges from the style or the bounds rounded to ticks, and
// draws title, axis labels, grid, ticks and tick labels. With x_categories the x axis gets one
// labelled slot per category instead of numeric ticks (bar charts and timelines).
// With style.legend, room for a legend of `legend_labels` is kept right of the data area, so the
// legend never hides data.
Canvas make_canvas(const PlotStyle& style, Bounds bounds, const std::vector<std::string>& legend_labels,
                   const std::vector<std::string>* x_categories = nullptr,
                   const std::vector<std::string>* y_categories = nullptr);

// Legend box right of the data area, top aligned: one swatch + label per entry.
void draw_legend(Canvas& c, const std::vector<std::string>& labels, const std::vector<cv::Scalar>& colours);

// Text helpers (Hershey simplex, anti-aliased).
void put_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale, const cv::Scalar& colour,
              int thickness = 1);
cv::Size text_size(const std::string& text, double scale, int thickness = 1);
// Short tick label: no trailing zeros, "1.5", "20", "0.001", "1e+06".
std::string tick_label(double v, double step);

inline const cv::Scalar kBlack(0, 0, 0), kGrey(150, 150, 150), kLightGrey(225, 225, 225), kWhite(255, 255, 255);

}  // namespace mvskel::eval::report::plotting
