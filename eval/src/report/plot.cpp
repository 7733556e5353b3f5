// The report's figures as gnuplot scripts (plot.hpp), run by report/gnuplot.hpp: the data go
// inline as datablocks ($name << EOD, gnuplot 5.4 manual "Inline data and datablocks"), the PNG
// to write_via_temp's temporary, which is renamed into place once gnuplot has succeeded.
#include "mvskel/eval/report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mvskel/core/io/atomic_file.hpp"
#include "report/gnuplot.hpp"

namespace mvskel::eval::report {

namespace {

using gnuplot::number;
using gnuplot::quote;

// Matplotlib's "tab10" without its grey (grey is the unpaired tracks' colour), then six colours
// at least as far from these and from each other as tab10's closest pair (blue and cyan, 76 in
// RGB units), so the twelve Table I joints all differ.
constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#bcbd22", "#17becf", "#000080",
                                    "#800000", "#006400", "#ff00ff", "#00ff7f", "#7fff00"};
constexpr std::size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];

// Font: DejaVu Sans (Debian's fonts-dejavu-core, installed by install-deps), named, so the text
// and with it the layout do not depend on which fonts fontconfig would pick by default.
constexpr const char* kFont = "DejaVu Sans,10";

// What every figure starts with: terminal, output, labels, ranges, legend.
std::string preamble(const std::filesystem::path& out, const PlotStyle& style) {
  auto range = [](const std::optional<double>& lo, const std::optional<double>& hi) {
    return "[" + (lo ? number(*lo) : std::string("*")) + ":" + (hi ? number(*hi) : std::string("*")) + "]";
  };
  if (style.width_px <= 0 || style.height_px <= 0)
    throw std::logic_error("plot: size " + std::to_string(style.width_px) + " x " + std::to_string(style.height_px) +
                           " px is not positive");
  std::ostringstream s;
  s << "set encoding utf8\n"
    << "set terminal pngcairo size " << style.width_px << "," << style.height_px << " font " << quote(kFont)
    << " noenhanced background rgb 'white'\n"
    << "set output " << quote(out.string()) << "\n"
    << "set title " << quote(style.title) << "\n"
    << "set xlabel " << quote(style.x_label) << "\n"
    << "set ylabel " << quote(style.y_label) << "\n"
    << "set xrange " << range(style.x_min, style.x_max) << "\n"
    << "set yrange " << range(style.y_min, style.y_max) << "\n"
    << "set datafile missing 'NaN'\n"
    << "set grid\n";
  // Outside the data area, so the legend never hides data.
  if (style.legend) s << "set key outside right top Left reverse\n";
  else s << "unset key\n";
  return s.str();
}

// Runs `script` and renames its PNG (written to the temporary `script_for` is given) to `png`.
template <class ScriptFor>
void render(const std::filesystem::path& png, const ScriptFor& script_for) {
  core::io::write_via_temp(png, [&](const std::filesystem::path& tmp) { gnuplot::run(script_for(tmp)); });
}

// A datablock of rows of numbers; a row with a non-finite number is left out, or with
// `break_at_nan` written as a blank line, which ends a line segment (gnuplot: "a blank line
// in the data ... breaks the line").
std::string datablock(const std::string& name, const std::vector<std::vector<double>>& rows, bool break_at_nan) {
  std::string s = "$" + name + " << EOD\n";
  for (const std::vector<double>& row : rows) {
    const bool finite = std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); });
    if (!finite) {
      if (break_at_nan) s += "\n";
      continue;
    }
    for (std::size_t k = 0; k < row.size(); ++k) s += (k ? " " : "") + number(row[k]);
    s += "\n";
  }
  return s + "EOD\n";
}

bool has_finite_row(const std::vector<std::vector<double>>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const std::vector<double>& r) {
    return std::all_of(r.begin(), r.end(), [](double v) { return std::isfinite(v); });
  });
}

std::vector<std::vector<double>> xy_rows(const Series& s) {
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) rows.push_back({s.x[i], s.y[i]});
  return rows;
}

// A figure with no data still gets its axes: gnuplot cannot autoscale an empty plot, so an unset
// end of a range is the other end -+ 1, or 0 and 1 when both are unset, and the plot command draws
// nothing.
std::string empty_plot(const PlotStyle& style) {
  auto fixed = [](const char* axis, const std::optional<double>& lo, const std::optional<double>& hi) {
    const double a = lo ? *lo : hi ? *hi - 1.0 : 0.0;
    const double b = hi ? *hi : a + 1.0;
    return std::string("set ") + axis + "range [" + number(a) + ":" + number(b) + "]\n";
  };
  return fixed("x", style.x_min, style.x_max) + fixed("y", style.y_min, style.y_max) + "plot NaN notitle\n";
}

// The plot command from its clauses.
std::string plot_command(const std::vector<std::string>& clauses) {
  std::string s = "plot ";
  for (std::size_t k = 0; k < clauses.size(); ++k) s += (k ? ", \\\n     " : "") + clauses[k];
  return s + "\n";
}

// One series of points or lines: its data when it has any; a legend entry either way (a NaN
// function draws nothing but its key sample).
void add_series(std::string& blocks, std::vector<std::string>& clauses, std::size_t k, const Series& s,
                const std::string& style_of_data, const std::string& style_of_key) {
  const std::string name = "s" + std::to_string(k);
  const auto rows = xy_rows(s);
  if (style_of_data == style_of_key) {
    if (has_finite_row(rows)) {
      blocks += datablock(name, rows, true);
      clauses.push_back("$" + name + " using 1:2 " + style_of_data + " title " + quote(s.label));
    } else {
      clauses.push_back("NaN " + style_of_key + " title " + quote(s.label));
    }
    return;
  }
  if (has_finite_row(rows)) {
    blocks += datablock(name, rows, false);
    clauses.push_back("$" + name + " using 1:2 " + style_of_data + " notitle");
  }
  clauses.push_back("NaN " + style_of_key + " title " + quote(s.label));
}

}  // namespace

std::size_t palette_size() { return kPaletteSize; }

std::string series_colour(std::size_t i) { return kPalette[i % kPaletteSize]; }

std::string unpaired_colour() { return "#b4b4b4"; }

void write_line_plot(const std::filesystem::path& png, const std::vector<Series>& series, const PlotStyle& style) {
  render(png, [&](const std::filesystem::path& tmp) {
    std::string blocks;
    std::vector<std::string> clauses;
    const double width = series.size() <= 4 ? 2.0 : 1.5;  // many overlapping curves read better thin
    bool any = false;
    for (std::size_t k = 0; k < series.size(); ++k) {
      any = any || has_finite_row(xy_rows(series[k]));
      const std::string look = "with lines lw " + number(width) + " lc rgb " + quote(series_colour(k)) + " dt " +
                               std::to_string(1 + k / kPaletteSize);
      add_series(blocks, clauses, k, series[k], look, look);
    }
    return preamble(tmp, style) + blocks + (any ? plot_command(clauses) : empty_plot(style));
  });
}

void write_scatter_plot(const std::filesystem::path& png, const std::vector<Series>& series, const PlotStyle& style,
                        double point_size) {
  // Filled circle, square, triangle, diamond (gnuplot's pngcairo point types 7, 5, 9, 13).
  constexpr int kPointTypes[] = {7, 5, 9, 13};
  render(png, [&](const std::filesystem::path& tmp) {
    std::string blocks;
    std::vector<std::string> clauses;
    bool any = false;
    for (std::size_t k = 0; k < series.size(); ++k) {
      any = any || has_finite_row(xy_rows(series[k]));
      const std::string look = "with points pt " + std::to_string(kPointTypes[(k / kPaletteSize) % 4]) + " lc rgb " +
                               quote(series_colour(k));
      // The key shows a point big enough to read its colour; the data keep their small points.
      add_series(blocks, clauses, k, series[k], look + " ps " + number(point_size), look + " ps 1.5");
    }
    return preamble(tmp, style) + blocks + (any ? plot_command(clauses) : empty_plot(style));
  });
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

void write_track_timeline(const std::filesystem::path& png, const std::vector<TrackSpan>& spans,
                          const PlotStyle& style) {
  // Rows: track ids in increasing order, row r at y = r on a reversed axis (top to bottom).
  std::set<int> track_set, truth_set;
  for (const TrackSpan& s : spans) {
    track_set.insert(s.track_id);
    if (s.truth_id >= 0) truth_set.insert(s.truth_id);
  }
  const std::vector<int> tracks(track_set.begin(), track_set.end());
  // One datablock per colour: each GT person (in increasing id), then the unpaired tracks.
  std::map<int, std::vector<std::vector<double>>> rows_of_truth;
  for (const TrackSpan& s : spans) {
    const auto row = static_cast<double>(std::lower_bound(tracks.begin(), tracks.end(), s.track_id) - tracks.begin());
    rows_of_truth[s.truth_id >= 0 ? s.truth_id : -1].push_back({s.begin_s, s.end_s, row});
  }
  render(png, [&](const std::filesystem::path& tmp) {
    std::string script = preamble(tmp, style);
    if (tracks.empty()) return script + "unset ytics\n" + empty_plot(style);
    // At most about 40 row labels, so they stay legible with many short-lived tracks.
    const std::size_t label_every = tracks.size() / 40 + 1;
    script += "set yrange [" + number(static_cast<double>(tracks.size()) - 0.5) + ":-0.5]\nset ytics (";
    for (std::size_t r = 0; r < tracks.size(); r += label_every)
      script += (r ? ", " : "") + quote("track " + std::to_string(tracks[r])) + " " + std::to_string(r);
    script += ")\nset grid noytics\nset style fill solid 1.0 noborder\n";
    // Time from the scene's start (or the earliest span) to the last span's end, not to the
    // next tick past it: the lanes end where the run ended.
    if (!style.x_min && !style.x_max) {
      double t0 = 0.0, t1 = 0.0;
      for (const TrackSpan& s : spans) t0 = std::min(t0, s.begin_s), t1 = std::max(t1, s.end_s);
      if (t1 > t0) script += "set xrange [" + number(t0) + ":" + number(t1) + "]\n";
    }
    std::vector<std::string> clauses;
    std::size_t colour_rank = 0;
    for (const auto& [truth, rows] : rows_of_truth) {
      if (truth < 0) continue;
      const std::string name = "gt" + std::to_string(truth);
      script += datablock(name, rows, false);
      clauses.push_back("$" + name + " using (($1+$2)/2):3:1:2:($3-0.3):($3+0.3) with boxxyerror lc rgb " +
                        quote(series_colour(colour_rank++)) + " title " + quote("GT " + std::to_string(truth)));
    }
    if (const auto it = rows_of_truth.find(-1); it != rows_of_truth.end()) {
      script += datablock("unpaired", it->second, false);
      clauses.push_back("$unpaired using (($1+$2)/2):3:1:2:($3-0.3):($3+0.3) with boxxyerror lc rgb " +
                        quote(unpaired_colour()) + " title 'unpaired'");
    }
    return script + plot_command(clauses);
  });
}

void write_bar_chart(const std::filesystem::path& png, const std::vector<std::string>& categories,
                     const std::vector<BarSeries>& series, const PlotStyle& style) {
  PlotStyle from_zero = style;
  if (!from_zero.y_min) from_zero.y_min = 0.0;
  render(png, [&](const std::filesystem::path& tmp) {
    std::string script = preamble(tmp, from_zero);
    const double n_categories = static_cast<double>(categories.size());
    std::string tics = "set xtics (";
    std::size_t label_chars = 0;
    for (std::size_t i = 0; i < categories.size(); ++i) {
      tics += (i ? ", " : "") + quote(categories[i]) + " " + std::to_string(i);
      label_chars += categories[i].size() + 2;
    }
    // Labels that would not fit side by side (about 7 px a character at 10 pt) are slanted.
    const bool slant = static_cast<double>(label_chars) * 7.0 > 0.7 * style.width_px;
    script += tics + ")" + (slant ? " rotate by 30 right" : "") + "\nset grid noxtics ytics\n";
    if (!style.x_min && !style.x_max) script += "set xrange [-0.5:" + number(n_categories - 0.5) + "]\n";
    // Groups 0.8 wide around each category's tick; bars side by side with a small gap.
    const double bar_w = series.empty() ? 0.8 : 0.8 / static_cast<double>(series.size());
    // Room above the tallest bar or error bar, so none ends on the border.
    script += "set boxwidth " + number(0.92 * bar_w) + " absolute\nset offsets 0, 0, graph 0.05, 0\n";
    std::vector<std::string> clauses, error_clauses;
    bool any = false;
    for (std::size_t k = 0; k < series.size(); ++k) {
      const BarSeries& s = series[k];
      std::vector<std::vector<double>> bars, errors;
      for (std::size_t i = 0; i < std::min(s.values.size(), categories.size()); ++i) {
        const double x = static_cast<double>(i) - 0.4 + bar_w * (static_cast<double>(k) + 0.5);
        bars.push_back({x, s.values[i]});
        if (i < s.errors.size() && std::isfinite(s.errors[i]) && s.errors[i] > 0)
          errors.push_back({x, s.values[i], s.errors[i]});
      }
      const std::string fill =
          k < kPaletteSize ? "fs solid 1.0 noborder" : "fs pattern " + std::to_string(k / kPaletteSize) + " noborder";
      const std::string look = "with boxes " + fill + " lc rgb " + quote(series_colour(k));
      const std::string name = "b" + std::to_string(k);
      if (has_finite_row(bars)) {
        any = true;
        script += datablock(name, bars, false);
        clauses.push_back("$" + name + " using 1:2 " + look + " title " + quote(s.label));
      } else {
        clauses.push_back("NaN " + look + " title " + quote(s.label));
      }
      if (has_finite_row(errors)) {
        script += datablock("e" + std::to_string(k), errors, false);
        error_clauses.push_back("$e" + std::to_string(k) + " using 1:2:3 with yerrorbars lc rgb 'black' lw 1 pt 7 ps 0.4 notitle");
      }
    }
    // Error bars (a dot at the mean) over all the bars, so a neighbour's bar never hides one.
    clauses.insert(clauses.end(), error_clauses.begin(), error_clauses.end());
    return script + (any ? plot_command(clauses) : empty_plot(from_zero));
  });
}

}  // namespace mvskel::eval::report
