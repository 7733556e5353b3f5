// report.html's writer: the chart series (gaps as nulls), the playback JSON (integer mm, nulls for
// missing joints), the page (libraries and data inlined, nothing that closes a <script> early),
// and the one-line refusal when the library cache is missing. The page's behaviour in a browser
// is tested in tests/tools/report_view_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "mvskel/eval/report/report_html.hpp"

namespace mvskel::eval::report {
namespace {

namespace fs = std::filesystem;

core::PersonPose standing(double x) {
  core::PersonPose p;
  p.person_id = 1;
  for (int j = 0; j < core::kNumJoints; ++j) p.p_world_m[j] = Eigen::Vector3d(x, 0.0, 1.7 - 0.1 * j);
  return p;
}

core::CameraRig one_camera() {
  core::CameraRig rig;
  core::RigCamera c;
  c.name = "k0";
  c.calib = core::kinect_v2_preset();
  c.T_world_colour = core::look_at({-2.5, -2.5, 2.5}, {0, 0, 1});
  rig.cameras.push_back(c);
  return rig;
}

// The UKF outputs every joint for 2 s at 30 Hz except the right wrist between 0.5 s and 1.0 s.
metrics::PoseEvaluation wrist_gap_run() {
  metrics::PoseEvaluation pose(one_camera(), 0);
  for (int f = 0; f < 60; ++f) {
    const double t = f / 30.0;
    const std::vector<core::PersonPose> truth = {standing(0.5 * t)};
    metrics::EstimatedPerson e;
    e.id = 7;
    for (int j = 0; j < core::kNumJoints; ++j) {
      e.p_world_m[j] = truth[0].p_world_m[j] + Eigen::Vector3d(0.02, 0.0, 0.0);
      e.valid[j] = !(j == core::index(core::Joint::RWrist) && t >= 0.5 && t < 1.0);
    }
    pose.add(metrics::kMethodUkf, t, truth, std::vector<metrics::EstimatedPerson>{e});
  }
  return pose;
}

struct ScopedEnv {
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { old_.empty() ? ::unsetenv(name_) : ::setenv(name_, old_.c_str(), 1); }
  const char* name_;
  std::string old_;
};

// A library folder laid out as npm installs three and uplot, with small scripts in the files.
fs::path library_folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mvskel_report_html_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  core::io::write_file_atomic(d / "three/build/three.module.min.js", "export const REVISION = '160';");
  core::io::write_file_atomic(d / "three/examples/jsm/controls/OrbitControls.js", "export class OrbitControls {}");
  core::io::write_file_atomic(d / "uplot/dist/uPlot.iife.min.js", "var uPlot = function () {}; // </script> inside");
  core::io::write_file_atomic(d / "uplot/dist/uPlot.min.css", ".uplot { display: block; }");
  return d;
}

// The JSON between the data script's tags, with "<\/" turned back into "</".
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script id=\"mvskel-data\" type=\"application/json\">";
  const std::size_t a = page.find(open) + open.size();
  std::string text = page.substr(a, page.find("</script>", a) - a);
  for (std::size_t at = text.find("<\\/"); at != std::string::npos; at = text.find("<\\/", at)) text.replace(at, 3, "</");
  return nlohmann::json::parse(text);
}

TEST(ReportHtml, ErrorOverTimeHasNullWhereTheJointWasNotOutput) {
  const metrics::PoseEvaluation pose = wrist_gap_run();
  const nlohmann::json c = chart_series(pose, {}, {});
  const nlohmann::json& ukf = c["error_time"]["UKF"];
  const nlohmann::json& t = ukf["t"];
  ASSERT_TRUE(ukf["joints"].contains("r_wrist") && ukf["joints"].contains("r_elbow")) << ukf["joints"].dump();
  const nlohmann::json& wrist = ukf["joints"]["r_wrist"];
  const nlohmann::json& elbow = ukf["joints"]["r_elbow"];
  ASSERT_EQ(wrist.size(), t.size());
  ASSERT_GE(t.size(), 25u);  // 2 s in 1/15 s bins
  int gaps = 0;
  for (std::size_t b = 0; b < t.size(); ++b) {
    const double tb = t[b].get<double>();
    ASSERT_FALSE(elbow[b].is_null()) << tb;
    EXPECT_NEAR(elbow[b].get<double>(), 20.0, 0.11);  // every estimate is 2 cm off
    if (tb > 0.55 && tb < 0.95) {
      EXPECT_TRUE(wrist[b].is_null()) << tb;
      ++gaps;
    } else if (tb < 0.45 || tb > 1.05) {
      EXPECT_FALSE(wrist[b].is_null()) << tb;
    }
  }
  EXPECT_GE(gaps, 5);
  // Bars and scatter from the same samples.
  EXPECT_NEAR(c["joint_bars"]["methods"]["UKF"]["mean"][0].get<double>(), 20.0, 1e-6);
  EXPECT_EQ(c["error_distance"]["UKF"]["x"].size(), c["error_distance"]["UKF"]["y"].size());
  EXPECT_GT(c["error_distance"]["UKF"]["x"].size(), 100u);
}

TEST(ReportHtml, PlaybackJsonInIntegerMillimetresWithNullForMissingJoints) {
  Playback pb;
  pb.room_size_m = {6.0, 5.0};
  pb.wall_height_m = 3.0;
  pb.cameras = one_camera().cameras;
  PlaybackFrame f;
  f.stamp_s = 0.5;
  metrics::EstimatedPerson e;
  e.id = 3;
  e.p_world_m[0] = {1.2344, -0.5, 1.7};
  e.valid[0] = true;
  f.methods["UKF"] = {e};
  pb.frames.push_back(f);
  const nlohmann::json j = to_json(pb);
  EXPECT_EQ(j["room"]["size_m"], nlohmann::json({6.0, 5.0}));
  EXPECT_EQ(j["cameras"][0]["name"], "k0");
  EXPECT_NEAR(j["cameras"][0]["T"][3].get<double>(), -2.5, 1e-12);  // the camera centre's x
  const nlohmann::json& p = j["frames"][0]["methods"]["UKF"][0];
  EXPECT_EQ(p["id"], 3);
  ASSERT_EQ(p["j"].size(), 3u * core::kNumJoints);
  EXPECT_EQ(p["j"][0], 1234);
  EXPECT_EQ(p["j"][1], -500);
  EXPECT_EQ(p["j"][2], 1700);
  EXPECT_TRUE(p["j"][3].is_null());
}

TEST(ReportHtml, PageInlinesTheLibrariesAndTheData) {
  const fs::path libs = library_folder("inline");
  const nlohmann::json data = {{"title", "a </script> in the title"}, {"n", 3}};
  const std::string page = report_html(data, libs);
  EXPECT_EQ(page.find("/*MVSKEL_"), std::string::npos);  // every marker filled
  EXPECT_NE(page.find(".uplot { display: block; }"), std::string::npos);
  EXPECT_NE(page.find("var uPlot = function () {}; // <\\/script> inside"), std::string::npos);
  EXPECT_NE(page.find("\"three\":\"data:text/javascript;base64,"), std::string::npos);
  // base64 of "export const REVISION = '160';"
  EXPECT_NE(page.find("ZXhwb3J0IGNvbnN0IFJFVklTSU9OID0gJzE2MCc7"), std::string::npos);
  EXPECT_EQ(page_data(page), data);
  // Nothing loads from elsewhere: no src= or href= to a URL.
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  fs::remove(libs / "uplot/dist/uPlot.min.css");
  EXPECT_THROW(report_html(data, libs), std::runtime_error);
  fs::remove_all(libs);
}

TEST(ReportHtml, WriterSaysInOneLineWhenTheLibrariesAreMissing) {
  const fs::path dir = fs::temp_directory_path() / ("mvskel_report_html_out" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunReport r;
  r.title = "t";
  {
    ScopedEnv env("MVSKEL_REPORT_WEB_DIR", (dir / "absent").string());
    const std::optional<std::string> why = write_report_html(dir, r, nlohmann::json::object(), Playback{});
    ASSERT_TRUE(why.has_value());
    EXPECT_NE(why->find((dir / "absent").string()), std::string::npos);
    EXPECT_EQ(why->find('\n'), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "report.html"));
  }
  const fs::path libs = library_folder("writer");
  {
    ScopedEnv env("MVSKEL_REPORT_WEB_DIR", libs.string());
    EXPECT_FALSE(write_report_html(dir, r, nlohmann::json::object(), Playback{}).has_value());
    const nlohmann::json data = page_data(core::io::read_file(dir / "report.html").value());
    EXPECT_EQ(data["report"]["title"], "t");
    EXPECT_EQ(data["joints"].size(), static_cast<std::size_t>(core::kNumJoints));
    EXPECT_EQ(data["joints"][0], "head");
  }
  fs::remove_all(libs);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mvskel::eval::report
