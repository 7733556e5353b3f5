#include "scene/camera_parser.hpp"

#include "mvskel/core/io/iai_kinect2.hpp"
#include "mvskel/core/io/rig_file.hpp"
#include "mvskel/core/transform.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"
#include "scene/room_parser.hpp"
#include "scene/scene_paths.hpp"
#include "scene/sensor_parser.hpp"
#include "scene/text_format.hpp"

namespace mvskel::sim::scene {
namespace {

using core::yaml::MapReader;
using core::yaml::Range;
using core::yaml::Value;

core::ColourResolution parse_resolution(MapReader& r) {
  if (auto v = r.find("colour_resolution"))
    return v->as_enum<core::ColourResolution>(
        {{"qhd", core::ColourResolution::QHD540p}, {"full", core::ColourResolution::Full1080p}});
  return core::ColourResolution::QHD540p;  // what the simulator renders by default (iai_kinect2's qhd topics)
}

core::PinholeCamera parse_intrinsics(const Value& value) {
  MapReader r = value.as_map({"width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px", "distortion"});
  core::PinholeCamera c;
  const int max_side_px = core::io::CalibrationLimits::kMaxImageSide_px;
  c.width_px = static_cast<int>(r.get("width_px").as_integer(1, max_side_px));
  c.height_px = static_cast<int>(r.get("height_px").as_integer(1, max_side_px));
  c.fx_px = r.number("fx_px", Range::positive());
  c.fy_px = r.number("fy_px", Range::positive());
  c.cx_px = r.number("cx_px", Range::half_open(0.0, c.width_px));
  c.cy_px = r.number("cy_px", Range::half_open(0.0, c.height_px));
  if (auto d = r.find("distortion")) {
    const double max_k = core::io::CalibrationLimits::kMaxDistortion;
    const std::vector<double> k = d->as_numbers(5, Range::closed(-max_k, max_k));
    c.distortion = {k[0], k[1], k[2], k[3], k[4]};
  }
  return c;
}

// A Brown model whose polynomial folds back inside the image cannot be inverted there: every
// pixel along the border must survive undistort -> distort.
void check_distortion_invertible(const Value& where, const core::PinholeCamera& cam, const std::string& which) {
  const int steps = 16;
  for (int i = 0; i <= steps; ++i) {
    const double u = (cam.width_px - 1) * i / double(steps), v = (cam.height_px - 1) * i / double(steps);
    for (const Eigen::Vector2d& px : {Eigen::Vector2d(u, 0), Eigen::Vector2d(u, cam.height_px - 1),
                                     Eigen::Vector2d(0, v), Eigen::Vector2d(cam.width_px - 1, v)}) {
      const Eigen::Vector2d back = core::distort_pixel(cam, core::undistort_pixel(cam, px));
      if ((back - px).norm() > 1e-3)
        where.fail("the " + which + " camera's distortion cannot be inverted at pixel " + xy(px) +
                   " (the lens model folds back inside the image)");
    }
  }
}

core::KinectCalibration parse_model(const Value& value, const std::filesystem::path& base_dir) {
  if (value.is_scalar()) {
    const std::string name = value.as_string();
    if (name != "kinect_v2") value.fail("unknown camera model preset '" + name + "' (valid: kinect_v2)");
    return core::kinect_v2_preset(core::ColourResolution::QHD540p);
  }
  MapReader r = value.as_map({"preset", "colour_resolution", "calibration", "colour", "depth", "T_colour_depth",
                              "depth_shift_m"});
  const int forms = int(r.has("preset")) + int(r.has("calibration")) + int(r.has("colour") || r.has("depth"));
  if (forms != 1)
    r.fail("give exactly one of 'preset', 'calibration' (an iai_kinect2 directory) or explicit 'colour' and 'depth' "
           "intrinsics");
  core::KinectCalibration calib;
  if (auto p = r.find("preset")) {
    const std::string name = p->as_string();
    if (name != "kinect_v2") p->fail("unknown camera model preset '" + name + "' (valid: kinect_v2)");
    calib = core::kinect_v2_preset(parse_resolution(r));
  } else if (auto c = r.find("calibration")) {
    const std::filesystem::path dir = resolve_input_path(*c, base_dir, PathKind::Directory);
    core::io::IaiKinect2ReadOptions options;
    options.colour_resolution = parse_resolution(r);
    try {
      calib = core::io::read_iai_kinect2(dir, options);
    } catch (const core::InputError& e) {
      // Point at the scene key; the message keeps the calibration file and field.
      c->fail(e.what());
    }
    check_distortion_invertible(*c, calib.colour, "colour");
    check_distortion_invertible(*c, calib.depth, "depth");
  } else {
    const Value colour = r.get("colour"), depth = r.get("depth");
    calib.colour = parse_intrinsics(colour);
    calib.depth = parse_intrinsics(depth);
    check_distortion_invertible(colour, calib.colour, "colour");
    check_distortion_invertible(depth, calib.depth, "depth");
    calib.T_colour_depth = core::kinect_v2_preset().T_colour_depth;
    if (auto t = r.find("T_colour_depth")) {
      try {
        calib.T_colour_depth = core::isometry_from_matrix(t->as_matrix(4, 4), 1e-6);
      } catch (const core::InputError& e) {
        t->fail(e.message());
      }
      const double baseline_m = calib.T_colour_depth.translation().norm();
      if (baseline_m > core::io::CalibrationLimits::kMaxColourDepthBaseline_m)
        t->fail("the colour and depth cameras are " + std::to_string(baseline_m) +
                " m apart, more than 1 m (a Kinect v2's are 0.052 m)");
    }
    using Limits = core::io::CalibrationLimits;
    calib.depth_shift_m =
        r.number_or("depth_shift_m", 0.0, Range::closed(-Limits::kMaxDepthShift_m, Limits::kMaxDepthShift_m));
  }
  r.finish();  // e.g. colour_resolution next to explicit intrinsics has no effect: say so
  return calib;
}

core::Isometry3 parse_pose(const Value& value, const Room& room) {
  MapReader r = value.as_map({"position", "look_at", "up", "matrix"});
  core::Isometry3 T;
  Value position_value;
  if (auto m = r.find("matrix")) {
    if (r.has("position") || r.has("look_at") || r.has("up"))
      r.fail("give either 'matrix' or 'position' + 'look_at' (+ 'up'), not both");
    try {
      T = core::isometry_from_matrix(m->as_matrix(4, 4), 1e-6);
    } catch (const core::InputError& e) {
      m->fail(e.message());
    }
    position_value = *m;
  } else {
    position_value = r.get("position");
    const Eigen::Vector3d position = position_value.as_vector<3>();
    const Value target_value = r.get("look_at");
    const Eigen::Vector3d target = target_value.as_vector<3>();
    const auto up_value = r.find("up");
    const Eigen::Vector3d up = up_value ? up_value->as_vector<3>() : Eigen::Vector3d::UnitZ();
    if ((target - position).norm() < 1e-9) target_value.fail("look_at equals the camera position");
    if (up.norm() < 1e-9) up_value->fail("up must not be the zero vector");
    if ((target - position).normalized().cross(up.normalized()).norm() < 1e-6)
      (up_value ? *up_value : target_value)
          .fail("up " + xyz(up) + " is parallel to the viewing direction " + xyz((target - position).normalized()) +
                " (the image's up direction is undefined)");
    T = core::look_at(position, target, up);
  }
  if (auto problem = camera_position_problem(room, T.translation())) position_value.fail(*problem);
  return T;
}

sensor::CameraClockParams parse_clock(const Value& value, sensor::CameraClockParams c) {
  MapReader r = value.as_map({"rate_hz", "offset_s", "jitter_s", "drop_probability", "colour_depth_offset_s"});
  c.rate_hz = r.number_or("rate_hz", c.rate_hz, Range{0.0, 1000.0, false, true});
  c.offset_s = r.number_or("offset_s", c.offset_s, Range::closed(0.0, 3600.0));
  c.jitter_s = r.number_or("jitter_s", c.jitter_s, Range::closed(0.0, 1.0));
  c.drop_probability = r.number_or("drop_probability", c.drop_probability, Range::probability());
  c.colour_depth_offset_s = r.number_or("colour_depth_offset_s", c.colour_depth_offset_s, Range::closed(-1.0, 1.0));
  return c;
}

sensor::CalibrationErrorParams parse_calibration_error(const Value& value, sensor::CalibrationErrorParams e) {
  MapReader r = value.as_map({"rotation_deg", "translation_m", "focal_scale"});
  e.rotation_deg = r.number_or("rotation_deg", e.rotation_deg, Range::closed(0.0, 180.0));
  e.translation_m = r.number_or("translation_m", e.translation_m, Range::closed(0.0, 10.0));
  e.focal_scale = r.number_or("focal_scale", e.focal_scale, Range{0.0, 10.0, false, true});
  return e;
}

}  // namespace

CameraDefaults::CameraDefaults()
    : calib(core::kinect_v2_preset(core::ColourResolution::QHD540p)), sensor(*sensor::sensor_preset("kinect_v2")) {}

void check_name(const Value& value, const std::string& name) {
  if (auto problem = core::io::name_problem(name)) value.fail(*problem);
}

CameraDefaults parse_camera_defaults(const Value& value, const std::filesystem::path& base_dir) {
  CameraDefaults d;
  MapReader r = value.as_map_or_empty({"model", "clock", "sensor", "calibration_error"});
  if (auto m = r.find("model")) d.calib = parse_model(*m, base_dir);
  if (auto c = r.find("clock")) d.clock = parse_clock(*c, d.clock);
  if (auto s = r.find("sensor")) d.sensor = parse_sensor(*s, d.sensor);
  if (auto e = r.find("calibration_error")) d.calibration_error = parse_calibration_error(*e, d.calibration_error);
  return d;
}

SceneCamera parse_camera(const Value& value, const CameraDefaults& defaults, const Room& room,
                         const std::filesystem::path& base_dir) {
  MapReader r = value.as_map({"name", "model", "pose", "clock", "sensor", "calibration_error"});
  SceneCamera cam;
  cam.mark = value.mark();
  const Value name = r.get("name");
  cam.name = name.as_string();
  check_name(name, cam.name);
  // A camera's folder of a rendered run sits beside the run's own files (docs/formats.md).
  for (const char* file : {"manifest.json", "frames.jsonl", "ground_truth.jsonl", "rig.yaml", "detections.jsonl"})
    if (cam.name == file) name.fail("camera name '" + cam.name + "' is the name of a file of a rendered folder");
  cam.calib = defaults.calib;
  if (auto m = r.find("model")) cam.calib = parse_model(*m, base_dir);
  cam.T_world_colour = parse_pose(r.get("pose"), room);
  cam.clock = defaults.clock;
  if (auto c = r.find("clock")) cam.clock = parse_clock(*c, defaults.clock);
  cam.sensor = defaults.sensor;
  if (auto s = r.find("sensor")) cam.sensor = parse_sensor(*s, defaults.sensor);
  cam.calibration_error = defaults.calibration_error;
  if (auto e = r.find("calibration_error")) cam.calibration_error = parse_calibration_error(*e, defaults.calibration_error);
  return cam;
}

}  // namespace mvskel::sim::scene
