#include "mvskel/eval/report/report_html.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/eval/report/plot.hpp"
#include "mvskel/eval/report/plot_series.hpp"
#include "mvskel/eval/report/report_json.hpp"
#include "mvskel/eval/report/table_i.hpp"
#include "report/report_page.hpp"

namespace mvskel::eval::report {
namespace {

namespace fs = std::filesystem;

// The libraries the page inlines, relative to the npm cache's node_modules (tools/report-web/
// package.json pins their versions).
constexpr const char* kThreeModule = "three/build/three.module.min.js";
constexpr const char* kOrbitControls = "three/examples/jsm/controls/OrbitControls.js";
constexpr const char* kUplotScript = "uplot/dist/uPlot.iife.min.js";
constexpr const char* kUplotStyle = "uplot/dist/uPlot.min.css";

std::string read_library(const fs::path& modules_dir, const char* file) {
  const fs::path p = modules_dir / file;
  std::optional<std::string> text = core::io::read_file(p);
  if (!text) throw std::runtime_error("report.html: cannot read library " + p.string() + " (run tools/install-deps.sh)");
  return std::move(*text);
}

std::string base64(const std::string& in) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < in.size()) {
    const bool two = i + 1 < in.size();
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (two ? static_cast<unsigned char>(in[i + 1]) << 8 : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Text inside <script> or <style> ends at the first "</"; JSON and library text cannot close the
// element early once every "</" is written "<\/" (the same characters to a JS or JSON parser).
std::string script_safe(std::string s) {
  for (std::size_t at = s.find("</"); at != std::string::npos; at = s.find("</", at + 3)) s.replace(at, 2, "<\\/");
  return s;
}

void replace_once(std::string& page, const std::string& marker, const std::string& text) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("report.html template lacks " + marker);
  page.replace(at, marker.size(), text);
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

double round_to(double v, double step) { return std::round(v / step) * step; }

}  // namespace

fs::path report_web_modules_dir() {
  if (const char* d = std::getenv("MVSKEL_REPORT_WEB_DIR"); d && *d) return d;
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "mvskel" / "npm-report" / "node_modules";
  return {};
}

nlohmann::json chart_series(const metrics::PoseEvaluation& pose,
                            const std::map<std::string, const metrics::MotAccumulator*>& tracking,
                            const std::vector<double>& stamp_of_frame) {
  const std::vector<core::Joint> joints(kTableIJoints.begin(), kTableIJoints.end());
  nlohmann::json error_time = nlohmann::json::object(), error_distance = nlohmann::json::object();
  nlohmann::json bars = nlohmann::json::object();
  for (const auto& [method, acc] : pose.methods()) {
    const std::vector<metrics::PoseSample>& samples = acc.samples();
    double t_end = 0.0;
    for (const metrics::PoseSample& s : samples) t_end = std::max(t_end, s.stamp_s);
    const auto bins = static_cast<std::size_t>(std::floor(t_end / kPlaybackPeriod_s)) + 1;
    nlohmann::json t = nlohmann::json::array();
    for (std::size_t b = 0; b < bins; ++b) t.push_back(round_to((b + 0.5) * kPlaybackPeriod_s, 1e-4));
    nlohmann::json by_joint = nlohmann::json::object();
    for (const Series& s : error_over_time(samples, joints)) {
      std::vector<double> sum(bins, 0.0);
      std::vector<int> n(bins, 0);
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.y[i])) continue;  // a gap marker (error_over_time)
        const auto b = std::min(bins - 1, static_cast<std::size_t>(std::floor(s.x[i] / kPlaybackPeriod_s)));
        sum[b] += s.y[i];
        ++n[b];
      }
      nlohmann::json y = nlohmann::json::array();
      for (std::size_t b = 0; b < bins; ++b) y.push_back(n[b] ? nlohmann::json(round_to(sum[b] / n[b], 0.1)) : nlohmann::json(nullptr));
      by_joint[s.label] = std::move(y);
    }
    error_time[method] = {{"t", std::move(t)}, {"joints", std::move(by_joint)}};

    const std::map<std::string, std::vector<metrics::PoseSample>> one{{method, samples}};
    const Series d = error_vs_camera_distance(one).at(0);
    const std::size_t stride = d.x.size() / kScatterPointsPerMethod + 1;
    nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
    for (std::size_t i = 0; i < d.x.size(); i += stride) {
      x.push_back(round_to(d.x[i], 1e-3));
      y.push_back(round_to(d.y[i], 0.1));
    }
    error_distance[method] = {{"x", std::move(x)}, {"y", std::move(y)}};

    nlohmann::json mean = nlohmann::json::array(), stddev = nlohmann::json::array();
    for (core::Joint j : joints) {
      const metrics::RunningStats& st = acc.summary().joints[core::index(j)].error_mm;
      mean.push_back(finite_or_null(st.mean()));
      stddev.push_back(finite_or_null(st.stddev()));
    }
    bars[method] = {{"mean", std::move(mean)}, {"std", std::move(stddev)}};
  }
  nlohmann::json joint_names = nlohmann::json::array();
  for (core::Joint j : joints) joint_names.push_back(table_i_heading(j));
  nlohmann::json tracks = nlohmann::json::object();
  for (const auto& [method, acc] : tracking) {
    if (!acc) continue;
    nlohmann::json spans = nlohmann::json::array();
    for (const TrackSpan& s : track_spans(acc->events(), stamp_of_frame))
      spans.push_back({{"track", s.track_id}, {"truth", s.truth_id}, {"begin_s", s.begin_s}, {"end_s", s.end_s}});
    tracks[method] = std::move(spans);
  }
  return {{"error_time", std::move(error_time)},
          {"error_distance", std::move(error_distance)},
          {"joint_bars", {{"joints", std::move(joint_names)}, {"methods", std::move(bars)}}},
          {"tracks", std::move(tracks)}};
}

std::string report_html(const nlohmann::json& data, const fs::path& modules_dir) {
  const std::string three = read_library(modules_dir, kThreeModule);
  const std::string orbit = read_library(modules_dir, kOrbitControls);
  const std::string uplot = read_library(modules_dir, kUplotScript);
  const std::string uplot_css = read_library(modules_dir, kUplotStyle);
  // three.js ships as ES modules only; an import map of data: URLs lets the inline page module
  // import them by name, as it would from a server, with nothing fetched.
  const nlohmann::json import_map = {
      {"imports",
       {{"three", "data:text/javascript;base64," + base64(three)},
        {"three/addons/controls/OrbitControls.js", "data:text/javascript;base64," + base64(orbit)}}}};
  std::string page(kReportPageTemplate);
  replace_once(page, "/*MVSKEL_UPLOT_CSS*/", script_safe(uplot_css));
  replace_once(page, "/*MVSKEL_IMPORT_MAP*/", import_map.dump());
  replace_once(page, "/*MVSKEL_UPLOT*/", script_safe(uplot));
  replace_once(page, "/*MVSKEL_DATA*/", script_safe(data.dump()));
  return page;
}

std::optional<std::string> write_report_html(const fs::path& dir, const RunReport& r, const nlohmann::json& charts,
                                             const Playback& playback) {
  const fs::path modules = report_web_modules_dir();
  std::error_code ec;
  if (modules.empty() || !fs::is_directory(modules / "three", ec) || !fs::is_directory(modules / "uplot", ec))
    return "no report.html: the page's libraries are not in " + (modules.empty() ? std::string("$HOME") : modules.string()) +
           " (run tools/install-deps.sh)";
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < core::kNumJoints; ++j) joints.push_back(std::string(core::joint_name(static_cast<core::Joint>(j))));
  const nlohmann::json data = {
      {"report", to_json(r)}, {"charts", charts}, {"playback", to_json(playback)}, {"joints", std::move(joints)}};
  core::io::write_file_atomic(dir / "report.html", report_html(data, modules));
  return std::nullopt;
}

}  // namespace mvskel::eval::report
