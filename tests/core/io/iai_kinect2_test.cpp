// iai_kinect2 calibration directories: import of the real unit 001530565347 (public data from
// code-iai/iai_kinect2), write -> read round trip, and the errors for missing files and fields.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/iai_kinect2.hpp"
#include "mvskel/core/io/read_file.hpp"
#include "core/test_util.hpp"

namespace mvskel::core {
namespace {

const std::filesystem::path kUnit = test::fixture("iai_kinect2/001530565347");

std::string read_text(const std::filesystem::path& p) {
  return io::read_file(p).value_or("");
}

void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

cv::Mat read_matrix(const std::filesystem::path& file, const std::string& field) {
  cv::FileStorage fs(file.string(), cv::FileStorage::READ);
  cv::Mat m;
  fs[field] >> m;
  return m;
}

void copy_unit(const std::filesystem::path& to) {
  std::filesystem::create_directories(to);
  for (const auto& e : std::filesystem::directory_iterator(kUnit))
    std::filesystem::copy_file(e.path(), to / e.path().filename());
}

std::string error_of(const std::filesystem::path& dir) {
  try {
    io::read_iai_kinect2(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(IaiKinect2Import, ValuesAreTheFilesNumbers) {
  const KinectCalibration c = io::read_iai_kinect2(kUnit);
  // calib_color.yaml
  EXPECT_EQ(c.colour.width_px, 1920);
  EXPECT_EQ(c.colour.height_px, 1080);
  EXPECT_DOUBLE_EQ(c.colour.fx_px, 1.0664507059299046e+03);
  EXPECT_DOUBLE_EQ(c.colour.fy_px, 1.0656402050280681e+03);
  EXPECT_DOUBLE_EQ(c.colour.cx_px, 9.4765346542766179e+02);
  EXPECT_DOUBLE_EQ(c.colour.cy_px, 5.3970300703286716e+02);
  EXPECT_DOUBLE_EQ(c.colour.distortion.k1, 7.7355828816755193e-02);
  EXPECT_DOUBLE_EQ(c.colour.distortion.k2, -1.4462082685672481e-01);
  EXPECT_DOUBLE_EQ(c.colour.distortion.p1, 2.1641752178492200e-03);
  EXPECT_DOUBLE_EQ(c.colour.distortion.p2, -5.8784624693274097e-05);
  EXPECT_DOUBLE_EQ(c.colour.distortion.k3, 6.5928658920441113e-02);
  // calib_ir.yaml
  EXPECT_EQ(c.depth.width_px, 512);
  EXPECT_EQ(c.depth.height_px, 424);
  EXPECT_DOUBLE_EQ(c.depth.fx_px, 3.6496731702267442e+02);
  EXPECT_DOUBLE_EQ(c.depth.fy_px, 3.6551737376181524e+02);
  EXPECT_DOUBLE_EQ(c.depth.cx_px, 2.5718811161971558e+02);
  EXPECT_DOUBLE_EQ(c.depth.cy_px, 2.1076633827605099e+02);
  EXPECT_DOUBLE_EQ(c.depth.distortion.k1, 1.3130582923050710e-01);
  EXPECT_DOUBLE_EQ(c.depth.distortion.k2, -5.6542642706183710e-01);
  EXPECT_DOUBLE_EQ(c.depth.distortion.p1, -8.0520621689376211e-04);
  EXPECT_DOUBLE_EQ(c.depth.distortion.p2, 8.9795888371169499e-04);
  EXPECT_DOUBLE_EQ(c.depth.distortion.k3, 7.4514913877718258e-01);
  // calib_pose.yaml: the rotation is re-orthonormalised, which moves it by < 1e-9.
  Eigen::Matrix3d R;
  R << 9.9997005839575603e-01, -7.0809739419795568e-03, 3.1212369377215041e-03, 7.0823143798280494e-03,
      9.9997483247609131e-01, -4.1861371028645430e-04, -3.1181941911419594e-03, 4.4070675756725808e-04,
      9.9999504130897576e-01;
  EXPECT_LT((c.T_colour_depth.linear() - R).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_DOUBLE_EQ(c.T_colour_depth.translation().x(), -5.0322817050817453e-02);
  EXPECT_DOUBLE_EQ(c.T_colour_depth.translation().y(), 6.7773440425156423e-04);
  EXPECT_DOUBLE_EQ(c.T_colour_depth.translation().z(), -7.4011785484472906e-03);
  // calib_depth.yaml: depthShift is in millimetres.
  EXPECT_DOUBLE_EQ(c.depth_shift_m, -2.3750166734104035e+01 / 1000.0);
}

TEST(IaiKinect2Import, QhdHalvesTheColourCameraOnly) {
  io::IaiKinect2ReadOptions options;
  options.colour_resolution = ColourResolution::QHD540p;
  const KinectCalibration full = io::read_iai_kinect2(kUnit);
  const KinectCalibration qhd = io::read_iai_kinect2(kUnit, options);
  EXPECT_EQ(qhd.colour.width_px, 960);
  EXPECT_EQ(qhd.colour.height_px, 540);
  EXPECT_DOUBLE_EQ(qhd.colour.fx_px, full.colour.fx_px / 2);
  EXPECT_DOUBLE_EQ(qhd.colour.fy_px, full.colour.fy_px / 2);
  EXPECT_DOUBLE_EQ(qhd.colour.cx_px, (full.colour.cx_px + 0.5) / 2 - 0.5);
  EXPECT_DOUBLE_EQ(qhd.colour.cy_px, (full.colour.cy_px + 0.5) / 2 - 0.5);
  EXPECT_DOUBLE_EQ(qhd.colour.distortion.k1, full.colour.distortion.k1);
  EXPECT_DOUBLE_EQ(qhd.depth.fx_px, full.depth.fx_px);
}

TEST(IaiKinect2Import, ImageSizesAreParameters) {
  io::IaiKinect2ReadOptions options;
  options.depth_width_px = 640;
  options.depth_height_px = 480;
  EXPECT_EQ(io::read_iai_kinect2(kUnit, options).depth.width_px, 640);
}

TEST(IaiKinect2Export, WriteThenReadGivesTheSameCalibration) {
  test::ScratchDir dir;
  const KinectCalibration a = io::read_iai_kinect2(kUnit);
  io::write_iai_kinect2(dir.path() / "unit", a);
  const KinectCalibration b = io::read_iai_kinect2(dir.path() / "unit");
  // OpenCV writes doubles with 16 significant digits: the round trip is exact.
  for (const auto& [x, y] : {std::pair{a.colour, b.colour}, std::pair{a.depth, b.depth}}) {
    EXPECT_EQ(x.fx_px, y.fx_px);
    EXPECT_EQ(x.fy_px, y.fy_px);
    EXPECT_EQ(x.cx_px, y.cx_px);
    EXPECT_EQ(x.cy_px, y.cy_px);
    EXPECT_EQ(x.distortion.k1, y.distortion.k1);
    EXPECT_EQ(x.distortion.k2, y.distortion.k2);
    EXPECT_EQ(x.distortion.p1, y.distortion.p1);
    EXPECT_EQ(x.distortion.p2, y.distortion.p2);
    EXPECT_EQ(x.distortion.k3, y.distortion.k3);
  }
  EXPECT_LT((a.T_colour_depth.matrix() - b.T_colour_depth.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(a.depth_shift_m, b.depth_shift_m);
  // Nothing temporary is left next to the files.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path() / "unit")) ++files;
  EXPECT_EQ(files, 4);
}

TEST(IaiKinect2Export, EssentialAndFundamentalAgreeWithTheCalibrationTool) {
  // The unit's files were written by kinect2_calibration (cv::stereoCalibrate); recomputing E and F
  // from its R, t and K shows that the pose convention (p_colour = R p_ir + t) is the file's.
  test::ScratchDir dir;
  io::write_iai_kinect2(dir.path(), io::read_iai_kinect2(kUnit));
  const cv::Mat E0 = read_matrix(kUnit / "calib_pose.yaml", "essential");
  const cv::Mat E1 = read_matrix(dir.path() / "calib_pose.yaml", "essential");
  EXPECT_LT(cv::norm(E0 - E1, cv::NORM_INF), 1e-9 * cv::norm(E0, cv::NORM_INF));
  const cv::Mat F0 = read_matrix(kUnit / "calib_pose.yaml", "fundamental");
  const cv::Mat F1 = read_matrix(dir.path() / "calib_pose.yaml", "fundamental");
  EXPECT_LT(cv::norm(F0 - F1, cv::NORM_INF), 1e-6 * cv::norm(F0, cv::NORM_INF));
}

TEST(IaiKinect2Import, MissingFileIsNamed) {
  test::ScratchDir dir;
  copy_unit(dir.path());
  std::filesystem::remove(dir.path() / "calib_depth.yaml");
  const std::string e = error_of(dir.path());
  EXPECT_NE(e.find("calib_depth.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("missing calibration file"), std::string::npos) << e;
}

TEST(IaiKinect2Import, MissingFieldIsNamedWithItsFile) {
  test::ScratchDir dir;
  copy_unit(dir.path());
  std::string ir = read_text(dir.path() / "calib_ir.yaml");
  ir.replace(ir.find("cameraMatrix"), 12, "cameraMatrx");
  write_text(dir.path() / "calib_ir.yaml", ir);
  const std::string e = error_of(dir.path());
  EXPECT_NE(e.find("calib_ir.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("field 'cameraMatrix' is missing"), std::string::npos) << e;
}

TEST(IaiKinect2Import, MalformedFieldsAreErrors) {
  test::ScratchDir dir;
  copy_unit(dir.path());
  write_text(dir.path() / "calib_depth.yaml", "%YAML:1.0\n---\ndepthShift: [1, 2]\n");
  EXPECT_NE(error_of(dir.path()).find("depthShift: expected a number, got a sequence"), std::string::npos)
      << error_of(dir.path());
  copy_unit(dir.path() / "b");
  std::string pose = read_text(dir.path() / "b" / "calib_pose.yaml");
  pose.replace(pose.find("9.9997005839575603e-01"), 22, "1.9997005839575603e+00");  // not a rotation
  write_text(dir.path() / "b" / "calib_pose.yaml", pose);
  const std::string e = error_of(dir.path() / "b");
  EXPECT_NE(e.find("calib_pose.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find(": rotation: "), std::string::npos) << e;
  copy_unit(dir.path() / "c");
  write_text(dir.path() / "c" / "calib_color.yaml", "%YAML:1.0\n---\ncameraMatrix: [1, 2\n");
  EXPECT_NE(error_of(dir.path() / "c").find("calib_color.yaml"), std::string::npos);
}

// An imported calibration is held to what a scene may say itself (docs/scene-format.md): every
// number finite, depthShift within [-1, 1] m, the two cameras of one unit less than 1 m apart, the
// principal point in the image. Each case edits one field of the real unit.
TEST(IaiKinect2Import, ValuesNoSceneMaySayAreRefusedLikeTheScenesOwn) {
  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* field;  // the dotted path the message names
    const char* error;  // expected in the message after it
  };
  const Case cases[] = {
      {"calib_depth.yaml", "-2.3750166734104035e+01", ".Nan", "depthShift", "expected a finite number, got '.Nan'"},
      {"calib_depth.yaml", "-2.3750166734104035e+01", "1e300",
       "depthShift", "must be in [-1000, 1000] mm (a scene's depth_shift_m is limited to [-1, 1] m), got 1e+300"},
      {"calib_pose.yaml", "-5.0322817050817453e-02", ".Nan", "translation.data[", "expected a finite number, got '.Nan'"},
      {"calib_pose.yaml", "-5.0322817050817453e-02", "-2.5", "translation", "the colour and IR cameras are 2.50001 m"},
      {"calib_pose.yaml", "9.9997005839575603e-01", ".Inf", "rotation.data[", "expected a finite number, got '.Inf'"},
      {"calib_color.yaml", "1.0664507059299046e+03", ".Nan", "cameraMatrix.data[", "expected a finite number, got '.Nan'"},
      {"calib_ir.yaml", "2.5718811161971558e+02", "3000.", "cameraMatrix", "principal point (3000, "},
  };
  for (const Case& c : cases) {
    test::ScratchDir dir;
    copy_unit(dir.path());
    std::string text = read_text(dir.path() / c.file);
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.file << " has no " << c.from;
    text.replace(at, std::string(c.from).size(), c.to);
    write_text(dir.path() / c.file, text);
    const std::string e = error_of(dir.path());
    EXPECT_EQ(e.rfind((dir.path() / c.file).string() + ":", 0), 0u) << c.file << " " << c.to << ": " << e;
    EXPECT_NE(e.find(std::string(": ") + c.field), std::string::npos) << c.file << " " << c.to << ": " << e;
    EXPECT_NE(e.find(c.error), std::string::npos) << c.file << " " << c.to << ": " << e;
  }
}

// Found by fuzz_calibration: OpenCV allocates rows x cols elements as the header says before it
// finds the data too short, so a header of 2e9 columns took 48 GB. The header is checked before
// any element is read.
TEST(IaiKinect2Import, AMatrixHeaderBeyondACalibrationsSizeIsRefusedBeforeAnyElement) {
  for (const char* bad : {"cols: 2000000000", "cols: -1", "cols: x"}) {
    test::ScratchDir dir;
    copy_unit(dir.path());
    std::string text = read_text(dir.path() / "calib_ir.yaml");
    text.replace(text.find("cols: 3"), 7, bad);
    write_text(dir.path() / "calib_ir.yaml", text);
    const std::string e = error_of(dir.path());
    EXPECT_EQ(e.rfind((dir.path() / "calib_ir.yaml").string() + ":", 0), 0u) << e;
    EXPECT_NE(e.find(": cameraMatrix.cols: "), std::string::npos) << e;
    EXPECT_NE(e.find(std::string(bad) == "cols: x" ? "expected an integer, got 'x'" : "must be in [1, 16]"), std::string::npos)
        << bad << ": " << e;
  }
}

// Found by fuzz_calibration: a file whose document is not a mapping (a list, a bare number, nothing).
TEST(IaiKinect2Import, ADocumentThatIsNotAMappingIsAnInputError) {
  for (const char* text : {"%YAML:1.0\n---\n- 1\n- 2\n", "%YAML:1.0\n---\n42\n", "%YAML:1.0\n"}) {
    test::ScratchDir dir;
    copy_unit(dir.path());
    write_text(dir.path() / "calib_depth.yaml", text);
    const std::string e = error_of(dir.path());
    EXPECT_EQ(e.rfind((dir.path() / "calib_depth.yaml").string() + ":", 0), 0u) << text << ": " << e;
  }
}

// Found by fuzz_calibration: on this malformed file OpenCV's YAML parser throws std::length_error
// (a negative string length); the strict reader names the line.
TEST(IaiKinect2Import, AFileOpenCVsParserFailsOnIsAnInputError) {
  test::ScratchDir dir;
  copy_unit(dir.path());
  static const char kBytes[] = "\x25\x59\x41\x4d\x4c\x3a\x31\x2e\x30\x0a\x2d\x2d\x2d\x0a\x63\x61\x6d\x65\x72\x61\x4d\x61\x74\x72\x69\x78\x3a\x20\x21\x21\x6f\x70\x65\x6e\x63\x76\x2d\x6d\x61\x74\x72\x69\x78\x0a\x20\x20\x20\x73\x3a\x20\x33\x0a\x20\x20\x20\x3a\x64\x74\x20\x64\x0a\x20\x20\x20\x64\x61\x74\x61\x3a\x20\x5b\x20\x31\x37\x31\x36\x65\x2b\x30\x32\x2c\x20\x30\x2e\x2c\x20\x30\x2e\x2c\x20\x31\x2e\x20\x5d\x0a\x64\x69\x73\x74\x6f\x72\x74\x69\x6f\x6e\x43\x6f\x65\x66\x66\x69\x63\x69\x65\x6e\x74\x73\x3a\x20\x21\x21\x6f\x70\x65\x6e\x63\x76\x2d\x6d\x61\x74\x72\x69\x78\x0a\x20\x20\x20\x72\x6f\xd1\xdf\xa2\x0a";
  write_text(dir.path() / "calib_ir.yaml", std::string(kBytes, sizeof kBytes - 1));
  const std::string e = error_of(dir.path());
  EXPECT_EQ(e.rfind((dir.path() / "calib_ir.yaml").string() + ":", 0), 0u) << e;
}

TEST(IaiKinect2Import, NotADirectory) {
  const std::string e = error_of(kUnit / "calib_ir.yaml");
  EXPECT_NE(e.find("not a directory"), std::string::npos) << e;
}

}  // namespace
}  // namespace mvskel::core
