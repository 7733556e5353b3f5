// The report plots (plot.hpp) on the shared canvas (plot_canvas.hpp).
#include "mvskel/eval/report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

#include "report/plot_canvas.hpp"

namespace mvskel::eval::report {

using plotting::Canvas;

cv::Scalar series_colour(std::size_t i) {
  // Matplotlib's "tab10" palette (BGR), widely read as distinct, also by most colour-blind readers.
  static const cv::Scalar kPalette[10] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {40, 39, 214},
                                          {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                                          {34, 189, 188},  {207, 190, 23}};
  return kPalette[i % 10];
}

namespace {
void finish_legend(Canvas& c, const PlotStyle& style, const std::vector<std::string>& labels,
                   const std::vector<cv::Scalar>& colours) {
  if (style.legend) plotting::draw_legend(c, labels, colours);
}

std::vector<std::string> labels_of(const std::vector<Series>& series) {
  std::vector<std::string> l;
  for (const Series& s : series) l.push_back(s.label);
  return l;
}
std::vector<cv::Scalar> palette(std::size_t n) {
  std::vector<cv::Scalar> c;
  for (std::size_t i = 0; i < n; ++i) c.push_back(series_colour(i));
  return c;
}
}  // namespace

cv::Mat line_plot(const std::vector<Series>& series, const PlotStyle& style) {
  Canvas c = plotting::make_canvas(style, plotting::series_bounds(series), labels_of(series));
  cv::Mat area = c.image(c.area);
  const int thickness = series.size() <= 4 ? 2 : 1;  // many overlapping curves read better thin
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 1; i < n; ++i) {
      if (!std::isfinite(s.x[i - 1]) || !std::isfinite(s.y[i - 1]) || !std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
        continue;  // NaN breaks the line
      cv::line(area, c.to_px_int(s.x[i - 1], s.y[i - 1]), c.to_px_int(s.x[i], s.y[i]), series_colour(k), thickness, cv::LINE_AA);
    }
  }
  cv::rectangle(c.image, c.area, plotting::kBlack, 1);
  finish_legend(c, style, labels_of(series), palette(series.size()));
  return c.image;
}

cv::Mat scatter_plot(const std::vector<Series>& series, const PlotStyle& style, int dot_radius_px) {
  Canvas c = plotting::make_canvas(style, plotting::series_bounds(series), labels_of(series));
  cv::Mat area = c.image(c.area);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        cv::circle(area, c.to_px_int(s.x[i], s.y[i]), dot_radius_px, series_colour(k), cv::FILLED, cv::LINE_AA);
  }
  cv::rectangle(c.image, c.area, plotting::kBlack, 1);
  finish_legend(c, style, labels_of(series), palette(series.size()));
  return c.image;
}

std::vector<TrackSpan> track_spans(const std::vector<metrics::MotEvent>& events,
                                   const std::vector<double>& stamp_of_frame) {
  const auto nframes = static_cast<std::int64_t>(stamp_of_frame.size());
  auto span_end = [&](std::int64_t f) {
    if (f + 1 < nframes) return stamp_of_frame[f + 1];
    const double period = f > 0 ? stamp_of_frame[f] - stamp_of_frame[f - 1] : 0.0;
    return stamp_of_frame[f] + period;
  };
  struct Open {
    int truth_id;
    std::int64_t first, last;
  };
  std::map<int, Open> open;
  std::vector<TrackSpan> out;
  auto close = [&](int track, const Open& o) {
    out.push_back({track, o.truth_id, stamp_of_frame[o.first], span_end(o.last)});
  };
  for (const metrics::MotEvent& e : events) {
    if (e.type != metrics::MotEventType::Match && e.type != metrics::MotEventType::Switch &&
        e.type != metrics::MotEventType::FalsePositive)
      continue;
    if (e.frame < 0 || e.frame >= nframes) continue;
    const int truth = e.type == metrics::MotEventType::FalsePositive ? -1 : e.truth_id;
    auto it = open.find(e.track_id);
    if (it != open.end() && it->second.truth_id == truth && it->second.last + 1 == e.frame) {
      it->second.last = e.frame;
      continue;
    }
    if (it != open.end()) {
      close(it->first, it->second);
      open.erase(it);
    }
    open.emplace(e.track_id, Open{truth, e.frame, e.frame});
  }
  for (const auto& [track, o] : open) close(track, o);
  std::sort(out.begin(), out.end(), [](const TrackSpan& a, const TrackSpan& b) {
    return a.track_id != b.track_id ? a.track_id < b.track_id : a.begin_s < b.begin_s;
  });
  return out;
}

cv::Mat track_timeline(const std::vector<TrackSpan>& spans, const PlotStyle& style) {
  std::set<int> tracks, truths;
  bool unpaired = false;
  plotting::Bounds b{INFINITY, -INFINITY, 0, 1};
  for (const TrackSpan& s : spans) {
    tracks.insert(s.track_id);
    if (s.truth_id >= 0) truths.insert(s.truth_id);
    else unpaired = true;
    b.x_lo = std::min(b.x_lo, s.begin_s);
    b.x_hi = std::max(b.x_hi, s.end_s);
  }
  if (!(b.x_lo <= b.x_hi)) b.x_lo = 0, b.x_hi = 1;
  // Rows top to bottom in increasing track id: row r is drawn at y = n - 1 - r.
  const std::vector<int> track_list(tracks.begin(), tracks.end());
  std::vector<std::string> row_labels;
  for (auto it = track_list.rbegin(); it != track_list.rend(); ++it) row_labels.push_back("track " + std::to_string(*it));
  std::map<int, std::size_t> colour_of_truth;
  for (int t : truths) colour_of_truth.emplace(t, colour_of_truth.size());
  std::vector<std::string> labels;
  std::vector<cv::Scalar> colours;
  for (const auto& [t, k] : colour_of_truth) {
    labels.push_back("GT " + std::to_string(t));
    colours.push_back(series_colour(k));
  }
  if (unpaired) {
    labels.push_back("unpaired");
    colours.push_back(plotting::kGrey);
  }
  Canvas c = plotting::make_canvas(style, b, labels, nullptr, &row_labels);
  cv::Mat area = c.image(c.area);
  const double n = static_cast<double>(track_list.size());
  for (const TrackSpan& s : spans) {
    const auto r = static_cast<double>(std::lower_bound(track_list.begin(), track_list.end(), s.track_id) - track_list.begin());
    const double y_mid = n - 1 - r + 0.5;
    const cv::Scalar colour = s.truth_id >= 0 ? series_colour(colour_of_truth.at(s.truth_id)) : plotting::kGrey;
    cv::Point p0 = c.to_px_int(s.begin_s, y_mid + 0.3), p1 = c.to_px_int(s.end_s, y_mid - 0.3);
    p1.x = std::max(p1.x, p0.x + 1);
    cv::rectangle(area, p0, p1, colour, cv::FILLED);
  }
  cv::rectangle(c.image, c.area, plotting::kBlack, 1);
  finish_legend(c, style, labels, colours);
  return c.image;
}

cv::Mat bar_chart(const std::vector<std::string>& categories, const std::vector<BarSeries>& series,
                  const PlotStyle& style) {
  plotting::Bounds b{0, 1, 0, 0};
  for (const BarSeries& s : series)
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (!std::isfinite(s.values[i])) continue;
      const double e = i < s.errors.size() && std::isfinite(s.errors[i]) ? s.errors[i] : 0.0;
      b.y_lo = std::min(b.y_lo, s.values[i] - e);
      b.y_hi = std::max(b.y_hi, s.values[i] + e);
    }
  if (b.y_hi <= b.y_lo) b.y_hi = b.y_lo + 1;
  std::vector<std::string> labels;
  for (const BarSeries& s : series) labels.push_back(s.label);
  Canvas c = plotting::make_canvas(style, b, labels, &categories);
  cv::Mat area = c.image(c.area);
  const double group_w = 0.8, bar_w = series.empty() ? 0 : group_w / static_cast<double>(series.size());
  const double base = std::clamp(0.0, c.y_lo, c.y_hi);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const BarSeries& s = series[k];
    for (std::size_t i = 0; i < std::min(s.values.size(), categories.size()); ++i) {
      if (!std::isfinite(s.values[i])) continue;
      const double x0 = static_cast<double>(i) + 0.1 + bar_w * static_cast<double>(k);
      cv::rectangle(area, c.to_px_int(x0, s.values[i]), c.to_px_int(x0 + bar_w * 0.92, base), series_colour(k),
                    cv::FILLED);
      if (i < s.errors.size() && std::isfinite(s.errors[i]) && s.errors[i] > 0) {
        const double xm = x0 + bar_w * 0.46;
        const cv::Point top = c.to_px_int(xm, s.values[i] + s.errors[i]), bot = c.to_px_int(xm, s.values[i] - s.errors[i]);
        cv::line(area, top, bot, plotting::kBlack, 1);
        cv::line(area, {top.x - 3, top.y}, {top.x + 3, top.y}, plotting::kBlack, 1);
        cv::line(area, {bot.x - 3, bot.y}, {bot.x + 3, bot.y}, plotting::kBlack, 1);
      }
    }
  }
  cv::rectangle(c.image, c.area, plotting::kBlack, 1);
  finish_legend(c, style, labels, palette(series.size()));
  return c.image;
}

}  // namespace mvskel::eval::report
