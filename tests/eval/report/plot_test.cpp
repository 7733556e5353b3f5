// Report plots: right size, deterministic bytes, data actually drawn, ticks, track spans.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/eval/report/plot.hpp"
#include "mvskel/eval/report/run_report.hpp"
#include "report/plot_canvas.hpp"

namespace mvskel::eval::report {
namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path d = fs::path(MVSKEL_BINARY_DIR) / "test-output" / "eval" / "plots";
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  return core::io::read_file(p).value_or("");
}

// Pixels of exactly this BGR colour.
int count_colour(const cv::Mat& img, const cv::Scalar& c) {
  cv::Mat mask;
  cv::inRange(img, c, c, mask);
  return cv::countNonZero(mask);
}

std::vector<Series> error_series() {
  std::vector<Series> s(2);
  s[0].label = "r_wrist";
  s[1].label = "l_knee";
  for (int i = 0; i < 200; ++i) {
    const double t = i / 30.0;
    s[0].x.push_back(t);
    s[0].y.push_back(40 + 15 * std::sin(t));
    s[1].x.push_back(t);
    s[1].y.push_back(i == 100 ? std::nan("") : 70 + 10 * std::cos(2 * t));
  }
  return s;
}

TEST(NiceTicks, StepsOfOneTwoFive) {
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(0.3, 9.2, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(-3, 47, 5), (std::vector<double>{-10, 0, 10, 20, 30, 40, 50}));
  const auto small = nice_ticks(0.0012, 0.0049, 3);
  EXPECT_DOUBLE_EQ(small.front(), 0.001);
  EXPECT_DOUBLE_EQ(small.back(), 0.005);
  EXPECT_GE(nice_ticks(5, 5).size(), 2u);  // a single value still gets an axis
  EXPECT_EQ(plotting::tick_label(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(plotting::tick_label(20, 10), "20");
  EXPECT_EQ(plotting::tick_label(-1e-17, 0.5), "0");
}

TEST(Plots, HaveTheRequestedSizeAndDrawTheData) {
  PlotStyle style;
  style.width_px = 800;
  style.height_px = 450;
  style.title = "Error over time";
  style.x_label = "time (s)";
  style.y_label = "error (mm)";
  const cv::Mat line = line_plot(error_series(), style);
  EXPECT_EQ(line.size(), cv::Size(800, 450));
  EXPECT_EQ(line.type(), CV_8UC3);
  EXPECT_GT(count_colour(line, series_colour(0)), 300);  // the curves are drawn...
  EXPECT_GT(count_colour(line, series_colour(1)), 300);
  const cv::Mat empty = line_plot({}, style);
  EXPECT_EQ(count_colour(empty, series_colour(0)), 0);  // ...and only when there is data

  const cv::Mat scatter = scatter_plot(error_series(), style);
  EXPECT_EQ(scatter.size(), cv::Size(800, 450));
  EXPECT_GT(count_colour(scatter, series_colour(1)), 200);

  const std::vector<std::string> joints = {"r_shoulder", "r_elbow", "r_wrist", "l_shoulder"};
  const std::vector<BarSeries> bars = {{"UKF", {20, 21, 24, 32}, {17, 17, 17, 23}}, {"MAF_30", {62, 63, 63, 83}, {}}};
  const cv::Mat bar = bar_chart(joints, bars, style);
  EXPECT_EQ(bar.size(), cv::Size(800, 450));
  EXPECT_GT(count_colour(bar, series_colour(0)), 1000);
  // Taller bars cover more pixels.
  EXPECT_GT(count_colour(bar, series_colour(1)), count_colour(bar, series_colour(0)));
  // Twelve long category names do not fit side by side: they are written vertically, and the
  // plot keeps its size.
  std::vector<std::string> many;
  std::vector<BarSeries> three = {{"MAF_30", {}, {}}, {"MAF_40", {}, {}}, {"UKF", {}, {}}};
  for (int i = 0; i < 12; ++i) {
    many.push_back("joint_number_" + std::to_string(i));
    for (int k = 0; k < 3; ++k) three[k].values.push_back(20.0 + 10 * k + i);
  }
  const cv::Mat wide = bar_chart(many, three, style);
  EXPECT_EQ(wide.size(), cv::Size(800, 450));
  EXPECT_GT(count_colour(wide, series_colour(2)), 1000);
  core::io::write_png(out_dir() / "bar12.png", wide, kPlotPngCompression);
  core::io::write_png(out_dir() / "line.png", line, kPlotPngCompression);
  core::io::write_png(out_dir() / "scatter.png", scatter, kPlotPngCompression);
  core::io::write_png(out_dir() / "bar.png", bar, kPlotPngCompression);
}

TEST(Plots, SameDataGivesByteIdenticalPng) {
  PlotStyle style;
  style.title = "determinism";
  core::io::write_png(out_dir() / "a.png", line_plot(error_series(), style), kPlotPngCompression);
  core::io::write_png(out_dir() / "b.png", line_plot(error_series(), style), kPlotPngCompression);
  const std::string a = slurp(out_dir() / "a.png"), b = slurp(out_dir() / "b.png");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  auto changed = error_series();
  changed[0].y[50] += 30;
  core::io::write_png(out_dir() / "c.png", line_plot(changed, style), kPlotPngCompression);
  EXPECT_NE(slurp(out_dir() / "c.png"), a);
  const cv::Mat back = cv::imread((out_dir() / "a.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(cv::norm(back, line_plot(error_series(), style), cv::NORM_INF), 0.0);  // lossless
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

  PlotStyle style;
  style.title = "Track ids over time";
  style.x_label = "time (s)";
  const cv::Mat img = track_timeline(spans, style);
  EXPECT_EQ(img.size(), cv::Size(960, 540));
  EXPECT_GT(count_colour(img, series_colour(0)), 2000);  // GT 1's segments
  EXPECT_GT(count_colour(img, plotting::kGrey), 1000);   // the unpaired track
  core::io::write_png(out_dir() / "tracks.png", img, kPlotPngCompression);
}

}  // namespace
}  // namespace mvskel::eval::report
