// Report plots drawn by gnuplot: a valid PNG of the requested size, the same bytes for the same
// data, every series drawn in a colour of its own, gaps left open, error axes from zero, a clear
// error when gnuplot is missing or fails; and the data behind them (track spans, error series).
//
// Each test runs gnuplot a few times only (about a dozen runs in all), so the suite stays quick.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/io/read_file.hpp"
#include "mvskel/eval/report/plot.hpp"
#include "mvskel/eval/report/plot_series.hpp"
#include "mvskel/eval/report/table_i.hpp"
#include "report/gnuplot.hpp"

namespace mvskel::eval::report {
namespace {

namespace fs = std::filesystem;

fs::path out_dir(const std::string& name) {
  const fs::path d = fs::path(MVSKEL_BINARY_DIR) / "test-output" / "eval" / "plots" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) { return core::io::read_file(p).value_or(""); }

// "#rrggbb" as OpenCV's BGR.
cv::Vec3b bgr(const std::string& hex) {
  const auto byte = [&](int at) { return static_cast<unsigned char>(std::stoi(hex.substr(at, 2), nullptr, 16)); };
  return {byte(5), byte(3), byte(1)};
}

double rgb_distance(const cv::Vec3b& a, const cv::Vec3b& b) {
  double s = 0;
  for (int c = 0; c < 3; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
  return std::sqrt(s);
}

// The data area: the rectangle inside gnuplot's black border, found as the rows and columns in
// which most pixels are dark (ticks, text and the legend are much shorter).
struct Area {
  int left = 0, right = 0, top = 0, bottom = 0;  // the border's own rows and columns
  bool inside(int x, int y) const { return x > left + 1 && x < right - 1 && y > top + 1 && y < bottom - 1; }
  double x_of_column(int col, double x_lo, double x_hi) const {
    return x_lo + (x_hi - x_lo) * (col - left) / static_cast<double>(right - left);
  }
  int column_of(double x, double x_lo, double x_hi) const {
    return left + static_cast<int>(std::lround((x - x_lo) / (x_hi - x_lo) * (right - left)));
  }
};
Area data_area(const cv::Mat& img) {
  auto dark = [&](int x, int y) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
    return p[0] + p[1] + p[2] < 200;
  };
  std::optional<int> top, bottom, left, right;
  for (int y = 0; y < img.rows; ++y) {
    int n = 0;
    for (int x = 0; x < img.cols; ++x) n += dark(x, y);
    if (n > img.cols / 2) {
      if (!top) top = y;
      bottom = y;
    }
  }
  for (int x = 0; x < img.cols; ++x) {
    int n = 0;
    for (int y = 0; y < img.rows; ++y) n += dark(x, y);
    if (n > img.rows / 2) {
      if (!left) left = x;
      right = x;
    }
  }
  if (!top || !left) return {};
  return {*left, *right, *top, *bottom};
}

// Pixels within `tolerance` (RGB distance) of `colour` inside the data area, optionally only in
// columns [col_lo, col_hi].
int count_colour(const cv::Mat& img, const Area& a, const std::string& colour, int col_lo = 0, int col_hi = 1 << 30,
                 double tolerance = 40) {
  const cv::Vec3b c = bgr(colour);
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = std::max(0, col_lo); x <= std::min(img.cols - 1, col_hi); ++x)
      if (a.inside(x, y) && rgb_distance(img.at<cv::Vec3b>(y, x), c) <= tolerance) ++n;
  return n;
}

// The lowest row (largest y) holding `colour` in the data area; -1 when none.
int lowest_row_of(const cv::Mat& img, const Area& a, const std::string& colour) {
  const cv::Vec3b c = bgr(colour);
  for (int y = img.rows - 1; y >= 0; --y)
    for (int x = 0; x < img.cols; ++x)
      if (a.inside(x, y) && rgb_distance(img.at<cv::Vec3b>(y, x), c) <= 40) return y;
  return -1;
}

// Two curves on x in [0, 10]: "r_wrist" 25..55, "l_knee" 60..80 with no value for 4 < x < 6.
std::vector<Series> error_series() {
  std::vector<Series> s(2);
  s[0].label = "r_wrist";
  s[1].label = "l_knee";
  for (int i = 0; i <= 200; ++i) {
    const double x = i / 20.0;
    s[0].x.push_back(x);
    s[0].y.push_back(40 + 15 * std::sin(x));
    s[1].x.push_back(x);
    s[1].y.push_back(x > 4 && x < 6 ? std::nan("") : 70 + 10 * std::cos(2 * x));
  }
  return s;
}

PlotStyle error_style() {
  PlotStyle style;
  style.width_px = 800;
  style.height_px = 450;
  style.title = "Error over time";
  style.x_label = "time (s)";
  style.y_label = "error (mm)";
  style.x_min = 0.0;
  style.x_max = 10.0;
  style.y_min = 0.0;
  return style;
}

TEST(Palette, EnoughDistinctColoursForTheTableIJoints) {
  ASSERT_GE(palette_size(), kTableIJoints.size());
  std::set<std::string> seen;
  for (std::size_t i = 0; i < palette_size(); ++i) {
    seen.insert(series_colour(i));
    EXPECT_GT(rgb_distance(bgr(series_colour(i)), bgr("#ffffff")), 100) << series_colour(i) << " on white";
    EXPECT_GT(rgb_distance(bgr(series_colour(i)), bgr(unpaired_colour())), 70) << series_colour(i);
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_GT(rgb_distance(bgr(series_colour(i)), bgr(series_colour(k))), 70)
          << series_colour(i) << " vs " << series_colour(k);
  }
  EXPECT_EQ(seen.size(), palette_size());
  EXPECT_EQ(series_colour(palette_size()), series_colour(0));  // then dash patterns tell them apart
}

TEST(LinePlot, IsAPngOfTheRequestedSizeWithEverySeriesAndItsGaps) {
  const fs::path dir = out_dir("line");
  write_line_plot(dir / "line.png", error_series(), error_style());
  const cv::Mat img = cv::imread((dir / "line.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(800, 450));
  const Area a = data_area(img);
  ASSERT_GT(a.right - a.left, 400);
  ASSERT_GT(a.bottom - a.top, 250);
  EXPECT_GT(count_colour(img, a, series_colour(0)), 500);
  EXPECT_GT(count_colour(img, a, series_colour(1)), 500);
  // The gap: no l_knee pixel strictly inside 4 < x < 6 (a pixel of margin for the line's width),
  // while r_wrist runs through it.
  const int c4 = a.column_of(4.0, 0, 10) + 3, c6 = a.column_of(6.0, 0, 10) - 3;
  EXPECT_EQ(count_colour(img, a, series_colour(1), c4, c6), 0);
  EXPECT_GT(count_colour(img, a, series_colour(0), c4, c6), 50);
  // Either side of the gap l_knee is drawn.
  EXPECT_GT(count_colour(img, a, series_colour(1), a.column_of(3.0, 0, 10), c4 - 3), 20);
  EXPECT_GT(count_colour(img, a, series_colour(1), c6 + 3, a.column_of(7.0, 0, 10)), 20);
}

TEST(LinePlot, ErrorAxisStartsAtZero) {
  const fs::path dir = out_dir("axis");
  // r_wrist's lowest value, 25 mm, sits a quarter to a third of the way up an axis from 0 to the
  // top tick (80 to 100 mm); on gnuplot's own autoscale (from about 20 mm) it would sit at the
  // bottom, which the second plot shows, so the check can tell the two apart.
  PlotStyle style = error_style();
  write_line_plot(dir / "from_zero.png", error_series(), style);
  style.y_min.reset();
  write_line_plot(dir / "autoscaled.png", error_series(), style);
  auto height_of_lowest = [&](const fs::path& png) {
    const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
    const Area a = data_area(img);
    const int row = lowest_row_of(img, a, series_colour(0));
    return static_cast<double>(a.bottom - row) / (a.bottom - a.top);
  };
  const double from_zero = height_of_lowest(dir / "from_zero.png");
  EXPECT_GT(from_zero, 0.2);
  EXPECT_LT(from_zero, 0.35);
  EXPECT_LT(height_of_lowest(dir / "autoscaled.png"), 0.15);
}

TEST(LinePlot, SameDataGiveTheSameBytes) {
  const fs::path dir = out_dir("bytes");
  write_line_plot(dir / "a.png", error_series(), error_style());
  write_line_plot(dir / "b.png", error_series(), error_style());
  const std::string a = slurp(dir / "a.png"), b = slurp(dir / "b.png");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(a, b);
  auto changed = error_series();
  changed[0].y[50] += 30;
  write_line_plot(dir / "c.png", changed, error_style());
  EXPECT_NE(slurp(dir / "c.png"), a);
  // Nothing but the three figures is left in the folder (no script or data files).
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3);
}

TEST(ScatterPlot, DrawsEachSeriesInItsColour) {
  const fs::path dir = out_dir("scatter");
  PlotStyle style = error_style();
  style.x_min.reset();
  style.x_max.reset();
  write_scatter_plot(dir / "scatter.png", error_series(), style, 0.6);
  const cv::Mat img = cv::imread((dir / "scatter.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(img.size(), cv::Size(800, 450));
  const Area a = data_area(img);
  EXPECT_GT(count_colour(img, a, series_colour(0)), 300);
  EXPECT_GT(count_colour(img, a, series_colour(1)), 300);
  EXPECT_EQ(count_colour(img, a, series_colour(2)), 0);
}

TEST(BarChart, BarsStandOnZeroWithTwelveSlantedCategories) {
  const fs::path dir = out_dir("bars");
  std::vector<std::string> joints;
  std::vector<BarSeries> bars = {{"UKF", {}, {}}, {"MAF_30", {}, {}}, {"MAF_40", {}, {}}};
  for (core::Joint j : kTableIJoints) {
    joints.push_back(table_i_heading(j));
    bars[0].values.push_back(10);
    bars[0].errors.push_back(30);  // reaches below zero: cut at the axis, which stays at 0
    bars[1].values.push_back(60);
    bars[1].errors.push_back(5);
  }
  bars[2].values = {80, std::nan(""), 80};  // a missing value has no bar
  PlotStyle style;
  style.title = "Position error per joint (mean ± one std)";
  style.y_label = "error (mm)";
  write_bar_chart(dir / "bars.png", joints, bars, style);
  const cv::Mat img = cv::imread((dir / "bars.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(img.size(), cv::Size(960, 540));
  const Area a = data_area(img);
  const int ukf = count_colour(img, a, series_colour(0), 0, 1 << 30, 10);
  const int maf30 = count_colour(img, a, series_colour(1), 0, 1 << 30, 10);
  const int maf40 = count_colour(img, a, series_colour(2), 0, 1 << 30, 10);
  EXPECT_GT(ukf, 500);
  EXPECT_GT(maf30, 4 * ukf);  // six times as tall, as many bars
  EXPECT_GT(maf40, 0);
  EXPECT_LT(maf40, maf30 / 2);  // two bars, not twelve
  // The bars start at the bottom of the data area: the value axis runs from 0.
  EXPECT_GE(lowest_row_of(img, a, series_colour(0)), a.bottom - 3);
  EXPECT_GE(lowest_row_of(img, a, series_colour(1)), a.bottom - 3);
}

TEST(TrackSpans, FollowPairingsAndGaps) {
  metrics::MotAccumulator acc;
  std::vector<double> stamps;
  for (int f = 0; f < 10; ++f) {
    stamps.push_back(0.1 * f);
    std::vector<int> truth = {1}, tracks;
    if (f != 4) tracks.push_back(7);  // a gap at frame 4
    if (f >= 6) tracks.push_back(8);  // a false positive from frame 6
    Eigen::MatrixXd d(1, tracks.size());
    for (std::size_t k = 0; k < tracks.size(); ++k) d(0, static_cast<Eigen::Index>(k)) = tracks[k] == 7 ? 0.1 : NAN;
    acc.update(f, truth, tracks, d);
  }
  const auto spans = track_spans(acc.events(), stamps);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[0].track_id, 7);
  EXPECT_EQ(spans[0].truth_id, 1);
  EXPECT_DOUBLE_EQ(spans[0].begin_s, 0.0);
  EXPECT_NEAR(spans[0].end_s, 0.4, 1e-12);
  EXPECT_NEAR(spans[1].begin_s, 0.5, 1e-12);
  EXPECT_NEAR(spans[1].end_s, 1.0, 1e-12);  // one period past the last frame
  EXPECT_EQ(spans[2].track_id, 8);
  EXPECT_EQ(spans[2].truth_id, -1);

  const fs::path dir = out_dir("tracks");
  PlotStyle style;
  style.title = "Track ids over time";
  style.x_label = "time (s)";
  write_track_timeline(dir / "tracks.png", spans, style);
  const cv::Mat img = cv::imread((dir / "tracks.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(img.size(), cv::Size(960, 540));
  const Area a = data_area(img);
  EXPECT_GT(count_colour(img, a, series_colour(0), 0, 1 << 30, 10), 5000);  // GT 1's spans
  EXPECT_GT(count_colour(img, a, unpaired_colour(), 0, 1 << 30, 10), 2000);  // the false positive
  EXPECT_EQ(count_colour(img, a, series_colour(1), 0, 1 << 30, 10), 0);      // no second person
}

TEST(Plots, WithoutDataStillDrawTheirAxes) {
  const fs::path dir = out_dir("empty");
  PlotStyle style;
  style.y_min = 0.0;
  write_line_plot(dir / "line.png", {}, style);
  write_track_timeline(dir / "tracks.png", {}, style);
  for (const char* name : {"line.png", "tracks.png"}) {
    const cv::Mat img = cv::imread((dir / name).string(), cv::IMREAD_COLOR);
    ASSERT_EQ(img.size(), cv::Size(960, 540)) << name;
    const Area a = data_area(img);
    EXPECT_GT(a.right - a.left, 400) << name;
  }
  style.width_px = 0;
  EXPECT_THROW(write_line_plot(dir / "none.png", {}, style), std::logic_error);
  EXPECT_FALSE(fs::exists(dir / "none.png"));
}

TEST(Gnuplot, MissingOrFailingIsAClearError) {
  const fs::path dir = out_dir("errors");
  // No gnuplot on an empty PATH: the error names it and the install step, and no file appears.
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  ::setenv("PATH", "", 1);
  std::string message;
  try {
    write_line_plot(dir / "line.png", error_series(), error_style());
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(message.find("gnuplot"), std::string::npos) << message;
  EXPECT_NE(message.find("tools/install-deps.sh"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir));

  EXPECT_THROW(gnuplot::run("set terminal dumb\n", "/nonexistent/gnuplot"), std::runtime_error);
  // A script gnuplot rejects: its own message comes back.
  try {
    gnuplot::run("set terminal dumb\nset output '/dev/null'\nplot no_such_function(x)\n");
    ADD_FAILURE() << "a bad script was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot exited with status"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("undefined function"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(gnuplot::run("set terminal dumb\nset output '/dev/null'\nplot sin(x)\n"));
}

TEST(Gnuplot, QuotesAndNumbers) {
  EXPECT_EQ(gnuplot::quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot::quote("a\\nb\nc"), "'a\\nb c'");  // no escapes inside single quotes
  EXPECT_EQ(gnuplot::number(0.1), "0.1");
  EXPECT_EQ(gnuplot::number(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(gnuplot::number(std::nan("")), "NaN");
  EXPECT_EQ(gnuplot::number(INFINITY), "NaN");
}

TEST(ErrorOverTime, BreaksTheLineWhereAJointHasNoValue) {
  std::vector<metrics::PoseSample> samples;
  for (int f = 0; f <= 10; ++f) {
    const double t = 0.1 * f;
    samples.push_back({t, 1, 1, core::Joint::RWrist, 20.0 + f, NAN, NAN});
    if (f < 4 || f > 6) samples.push_back({t, 1, 1, core::Joint::LKnee, 50.0, NAN, NAN});
  }
  const auto series = error_over_time(samples, {core::Joint::RWrist, core::Joint::LKnee});
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].x.size(), 11u);  // every stamp, no break
  for (double y : series[0].y) EXPECT_TRUE(std::isfinite(y));
  ASSERT_EQ(series[1].x.size(), 9u);  // 8 values and one break between 0.3 s and 0.7 s
  EXPECT_TRUE(std::isnan(series[1].y[4]));
  EXPECT_NEAR(series[1].x[4], 0.5, 1e-12);
  EXPECT_NEAR(series[1].x[3], 0.3, 1e-12);
  EXPECT_NEAR(series[1].x[5], 0.7, 1e-12);
}

}  // namespace
}  // namespace mvskel::eval::report
