// Axes, ticks, labels and legend shared by the report plots (plot_canvas.hpp).
#include "report/plot_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace mvskel::eval::report {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {  // a single value: open a range around it
    const double pad = lo == 0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  const double rough = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(rough)));
  const double norm = rough / mag;
  const double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
  // Ticks as integer multiples of the step, so no rounding error accumulates along the axis.
  const auto k_lo = static_cast<long long>(std::floor(lo / step + 1e-9));
  const auto k_hi = static_cast<long long>(std::ceil(hi / step - 1e-9));
  std::vector<double> ticks;
  for (long long k = k_lo; k <= k_hi; ++k) ticks.push_back(static_cast<double>(k) * step + 0.0);
  return ticks;
}

namespace plotting {

namespace {
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickScale = 0.42, kLabelScale = 0.5, kTitleScale = 0.6;

// Text rotated by 90 degrees (reading bottom to top), its box's left edge at x and vertically
// centred on cy. OpenCV cannot draw rotated text, so it is drawn on a patch that is rotated.
void put_vertical_text(cv::Mat& img, const std::string& text, int x, int cy, double scale) {
  const cv::Size ts = text_size(text, scale);
  cv::Mat patch(ts.height + 8, ts.width + 4, CV_8UC3, kWhite);
  put_text(patch, text, {2, ts.height + 2}, scale, kBlack);
  cv::Mat rotated;
  cv::rotate(patch, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect dst(x, cy - rotated.rows / 2, rotated.cols, rotated.rows);
  dst &= cv::Rect(0, 0, img.cols, img.rows);
  if (dst.area() > 0) rotated(cv::Rect(0, 0, dst.width, dst.height)).copyTo(img(dst));
}
}  // namespace

void put_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale, const cv::Scalar& colour,
              int thickness) {
  cv::putText(img, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Size text_size(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline);
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * std::max(1.0, std::abs(step))) v = 0.0;
  char buf[32];
  const double a = std::abs(v);
  if (a != 0 && (a >= 1e6 || a < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.2g", v);
  } else {
    // Enough decimals to tell neighbouring ticks apart, then trailing zeros dropped.
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  std::string s = buf;
  if (s.find('.') != std::string::npos && s.find('e') == std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

cv::Point2d Canvas::to_px(double x, double y) const {
  const double u = (x - x_lo) / (x_hi - x_lo) * area.width;
  const double v = area.height - (y - y_lo) / (y_hi - y_lo) * area.height;
  return {u, v};
}

cv::Point Canvas::to_px_int(double x, double y) const {
  const cv::Point2d p = to_px(x, y);
  // Clamp far outliers so the int conversion is defined; drawing clips to the area anyway.
  return {static_cast<int>(std::lround(std::clamp(p.x, -1e6, 1e6))),
          static_cast<int>(std::lround(std::clamp(p.y, -1e6, 1e6)))};
}

Bounds series_bounds(const std::vector<Series>& series) {
  Bounds b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Series& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      b.x_lo = std::min(b.x_lo, s.x[i]);
      b.x_hi = std::max(b.x_hi, s.x[i]);
      b.y_lo = std::min(b.y_lo, s.y[i]);
      b.y_hi = std::max(b.y_hi, s.y[i]);
    }
  if (!(b.x_lo <= b.x_hi)) b.x_lo = 0, b.x_hi = 1;
  if (!(b.y_lo <= b.y_hi)) b.y_lo = 0, b.y_hi = 1;
  return b;
}

namespace {
constexpr int kLegendRowH = 18, kLegendSwatchW = 22;
int legend_width(const std::vector<std::string>& labels) {
  int widest = 0;
  for (const auto& s : labels) widest = std::max(widest, text_size(s, kTickScale).width);
  return widest + kLegendSwatchW + 18;
}
}  // namespace

Canvas make_canvas(const PlotStyle& style, Bounds b, const std::vector<std::string>& legend_labels,
                   const std::vector<std::string>* x_categories, const std::vector<std::string>* y_categories) {
  Canvas c;
  c.image = cv::Mat(std::max(style.height_px, 60), std::max(style.width_px, 80), CV_8UC3, kWhite);

  // Ranges: explicit, categorical, or the data's rounded out to ticks, with 3 % headroom so that
  // a value on a tick does not sit on the frame (a bound at exactly 0 stays: bars start there).
  const double y_pad = 0.03 * (b.y_hi - b.y_lo);
  if (b.y_hi != 0) b.y_hi += y_pad;
  if (b.y_lo != 0) b.y_lo -= y_pad;
  std::vector<double> xt, yt;
  if (x_categories) {
    c.x_lo = 0;
    c.x_hi = std::max<double>(1.0, static_cast<double>(x_categories->size()));
  } else {
    xt = nice_ticks(style.x_min.value_or(b.x_lo), style.x_max.value_or(b.x_hi));
    c.x_lo = style.x_min.value_or(xt.front());
    c.x_hi = style.x_max.value_or(xt.back());
  }
  if (y_categories) {
    c.y_lo = 0;
    c.y_hi = std::max<double>(1.0, static_cast<double>(y_categories->size()));
  } else {
    yt = nice_ticks(style.y_min.value_or(b.y_lo), style.y_max.value_or(b.y_hi));
    c.y_lo = style.y_min.value_or(yt.front());
    c.y_hi = style.y_max.value_or(yt.back());
  }
  if (!(c.x_hi > c.x_lo)) c.x_hi = c.x_lo + 1;
  if (!(c.y_hi > c.y_lo)) c.y_hi = c.y_lo + 1;
  const double x_step = xt.size() > 1 ? xt[1] - xt[0] : 1.0, y_step = yt.size() > 1 ? yt[1] - yt[0] : 1.0;

  // Margins sized to the labels they hold.
  int y_label_w = 0;
  if (y_categories)
    for (const auto& s : *y_categories) y_label_w = std::max(y_label_w, text_size(s, kTickScale).width);
  else
    for (double t : yt) y_label_w = std::max(y_label_w, text_size(tick_label(t, y_step), kTickScale).width);
  int x_label_h = text_size("0", kTickScale).height;
  int slot_w = 0;
  bool vertical_x = false;
  if (x_categories && !x_categories->empty()) {
    int widest = 0;
    for (const auto& s : *x_categories) widest = std::max(widest, text_size(s, kTickScale).width);
    const int legend_w = style.legend && !legend_labels.empty() ? legend_width(legend_labels) + 10 : 0;
    slot_w = (c.image.cols - y_label_w - 60 - legend_w) / static_cast<int>(x_categories->size());
    vertical_x = widest > slot_w - 4;
    if (vertical_x) x_label_h = widest;
  }
  const int left = 24 + y_label_w + (style.y_label.empty() ? 0 : 22);
  const int top = style.title.empty() ? 16 : 40;
  const int bottom = 18 + x_label_h + (style.x_label.empty() ? 0 : 26);
  const int right = 20 + (style.legend && !legend_labels.empty() ? legend_width(legend_labels) + 10 : 0);
  c.area = cv::Rect(left, top, std::max(10, c.image.cols - left - right), std::max(10, c.image.rows - top - bottom));
  cv::Mat& img = c.image;

  // Grid and ticks.
  for (double t : xt) {
    if (t < c.x_lo - 1e-12 || t > c.x_hi + 1e-12) continue;
    const int u = c.area.x + c.to_px_int(t, c.y_lo).x;
    cv::line(img, {u, c.area.y}, {u, c.area.br().y}, kLightGrey, 1);
    cv::line(img, {u, c.area.br().y}, {u, c.area.br().y + 4}, kBlack, 1);
    const std::string s = tick_label(t, x_step);
    const cv::Size ts = text_size(s, kTickScale);
    put_text(img, s, {u - ts.width / 2, c.area.br().y + 8 + ts.height}, kTickScale, kBlack);
  }
  for (double t : yt) {
    if (t < c.y_lo - 1e-12 || t > c.y_hi + 1e-12) continue;
    const int v = c.area.y + c.to_px_int(c.x_lo, t).y;
    cv::line(img, {c.area.x, v}, {c.area.br().x, v}, kLightGrey, 1);
    cv::line(img, {c.area.x - 4, v}, {c.area.x, v}, kBlack, 1);
    const std::string s = tick_label(t, y_step);
    const cv::Size ts = text_size(s, kTickScale);
    put_text(img, s, {c.area.x - 8 - ts.width, v + ts.height / 2}, kTickScale, kBlack);
  }
  if (x_categories) {
    for (std::size_t i = 0; i < x_categories->size(); ++i) {
      const int u = c.area.x + c.to_px_int(static_cast<double>(i) + 0.5, c.y_lo).x;
      const std::string& s = (*x_categories)[i];
      const cv::Size ts = text_size(s, kTickScale);
      if (vertical_x) put_vertical_text(img, s, u - ts.height / 2 - 4, c.area.br().y + 8 + ts.width / 2, kTickScale);
      else put_text(img, s, {u - ts.width / 2, c.area.br().y + 8 + ts.height}, kTickScale, kBlack);
    }
  }
  if (y_categories) {
    for (std::size_t i = 0; i < y_categories->size(); ++i) {
      const int v = c.area.y + c.to_px_int(c.x_lo, static_cast<double>(i) + 0.5).y;
      const std::string& s = (*y_categories)[i];
      const cv::Size ts = text_size(s, kTickScale);
      put_text(img, s, {c.area.x - 8 - ts.width, v + ts.height / 2}, kTickScale, kBlack);
    }
  }
  cv::rectangle(img, c.area, kBlack, 1);

  // Title and axis labels.
  if (!style.title.empty()) {
    const cv::Size ts = text_size(style.title, kTitleScale);
    put_text(img, style.title, {(img.cols - ts.width) / 2, 12 + ts.height}, kTitleScale, kBlack);
  }
  if (!style.x_label.empty()) {
    const cv::Size ts = text_size(style.x_label, kLabelScale);
    put_text(img, style.x_label, {c.area.x + (c.area.width - ts.width) / 2, img.rows - 10}, kLabelScale, kBlack);
  }
  if (!style.y_label.empty()) put_vertical_text(img, style.y_label, 4, c.area.y + c.area.height / 2, kLabelScale);
  return c;
}

void draw_legend(Canvas& c, const std::vector<std::string>& labels, const std::vector<cv::Scalar>& colours) {
  if (labels.empty()) return;
  const int row_h = kLegendRowH, swatch_w = kLegendSwatchW;
  const int w = legend_width(labels), h = row_h * static_cast<int>(labels.size()) + 8;
  cv::Rect box(c.area.br().x + 10, c.area.y, w, h);
  box &= cv::Rect(0, 0, c.image.cols, c.image.rows);
  cv::rectangle(c.image, box, kWhite, cv::FILLED);
  cv::rectangle(c.image, box, kGrey, 1);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int y = box.y + 4 + row_h * static_cast<int>(i) + row_h / 2;
    cv::rectangle(c.image, {box.x + 6, y - 5}, {box.x + 6 + swatch_w - 6, y + 4}, colours[i], cv::FILLED);
    put_text(c.image, labels[i], {box.x + 6 + swatch_w, y + 5}, kTickScale, kBlack);
  }
}

}  // namespace plotting
}  // namespace mvskel::eval::report
