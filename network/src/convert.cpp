#include "mvskel/network/convert.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "mvskel/core/error.hpp"
#include "mvskel/core/joints.hpp"
#include "mvskel/core/skeleton_bones.hpp"
#include "mvskel/network/topics.hpp"

namespace mvskel::network {
namespace {

// A C message's string field pointing at our own storage (the writer only reads it).
char* c_str(std::string& s) { return s.data(); }

template <class Seq, class T>
void point_sequence(Seq& seq, std::vector<T>& v) {
  seq._buffer = v.data();
  seq._length = static_cast<std::uint32_t>(v.size());
  seq._maximum = static_cast<std::uint32_t>(v.size());
  seq._release = false;
}

void set_header(msg::Header& h, double stamp_s, std::string& frame_id) {
  h.stamp = ros_time(stamp_s);
  h.frame_id = c_str(frame_id);
}

msg::Point point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d vec(const msg::Point& p) { return {p.x, p.y, p.z}; }

[[noreturn]] void bad(const std::string& topic, const std::string& what) {
  throw core::InputError({topic, 0, 0}, what);
}

void require_finite(double v, const std::string& topic, const char* field) {
  if (!std::isfinite(v)) bad(topic, std::string(field) + " is not finite");
}

// A palette of 10 well-separated colours (Tableau 10), cycled by track id.
msg::ColorRGBA colour_of_id(std::uint64_t id) {
  static constexpr float k[10][3] = {{0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.17f, 0.63f, 0.17f},
                                     {0.84f, 0.15f, 0.16f}, {0.58f, 0.40f, 0.74f}, {0.55f, 0.34f, 0.29f},
                                     {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f}, {0.74f, 0.74f, 0.13f},
                                     {0.09f, 0.75f, 0.81f}};
  const auto& c = k[id % 10];
  return {c[0], c[1], c[2], 1.0f};
}

const char* encoding_of(int cv_type) {
  switch (cv_type) {
    case CV_8UC3: return "bgr8";
    case CV_32FC1: return "32FC1";
    case CV_16UC1: return "16UC1";
    case CV_8UC1: return "mono8";
  }
  throw std::invalid_argument("ImageOut: no ROS encoding for OpenCV type " + std::to_string(cv_type));
}

}  // namespace

msg::Time ros_time(double stamp_s) {
  double sec = std::floor(stamp_s);
  long long ns = std::llround((stamp_s - sec) * 1e9);
  if (ns >= 1000000000LL) {
    sec += 1.0;
    ns -= 1000000000LL;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(ns)};
}

double seconds(const msg::Time& t) { return static_cast<double>(t.sec) + static_cast<double>(t.nanosec) * 1e-9; }

double wall_clock_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// ---- outgoing -------------------------------------------------------------------------------

const msg::Image& ImageOut::build(const cv::Mat& image, double stamp_s, const std::string& frame_id) {
  if (!image.isContinuous()) throw std::invalid_argument("ImageOut: the image must be continuous");
  frame_id_ = frame_id;
  encoding_ = encoding_of(image.type());
  set_header(m_.header, stamp_s, frame_id_);
  m_.height = static_cast<std::uint32_t>(image.rows);
  m_.width = static_cast<std::uint32_t>(image.cols);
  m_.encoding = c_str(encoding_);
  m_.is_bigendian = 0;
  m_.step = static_cast<std::uint32_t>(image.cols * image.elemSize());
  m_.data._buffer = image.data;
  m_.data._length = static_cast<std::uint32_t>(image.total() * image.elemSize());
  m_.data._maximum = m_.data._length;
  m_.data._release = false;
  return m_;
}

const msg::CameraInfo& CameraInfoOut::build(const core::PinholeCamera& c, double stamp_s, const std::string& frame_id) {
  frame_id_ = frame_id;
  set_header(m_.header, stamp_s, frame_id_);
  m_.height = static_cast<std::uint32_t>(c.height_px);
  m_.width = static_cast<std::uint32_t>(c.width_px);
  static char plumb_bob[] = "plumb_bob";
  m_.distortion_model = plumb_bob;
  const double d[5] = {c.distortion.k1, c.distortion.k2, c.distortion.p1, c.distortion.p2, c.distortion.k3};
  std::memcpy(d_, d, sizeof d_);
  m_.d._buffer = d_;
  m_.d._length = m_.d._maximum = 5;
  m_.d._release = false;
  const double k[9] = {c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1};
  const double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double p[12] = {c.fx_px, 0, c.cx_px, 0, 0, c.fy_px, c.cy_px, 0, 0, 0, 1, 0};
  std::memcpy(m_.k, k, sizeof k);
  std::memcpy(m_.r, r, sizeof r);
  std::memcpy(m_.p, p, sizeof p);
  m_.binning_x = m_.binning_y = 0;
  m_.roi = {};
  return m_;
}

const msg::CaptureInfo& CaptureInfoOut::build(const CaptureMeta& c) {
  name_ = c.camera_name;
  frame_id_ = topics::colour_frame(c.camera_name);
  set_header(m_.header, c.colour_stamp_s, frame_id_);
  m_.camera_name = c_str(name_);
  m_.camera_index = c.camera_index;
  m_.frame_index = c.frame_index;
  m_.stamp_s = c.stamp_s;
  m_.colour_stamp_s = c.colour_stamp_s;
  m_.capture_sequence = c.capture_sequence;
  m_.published_wall_s = c.published_wall_s;
  return m_;
}

const msg::SkeletonArray& SkeletonArrayOut::build(const core::Detection& d, double capture_wall_s,
                                                  const JointCovariance& covariance) {
  name_ = d.camera_name;
  frame_id_ = topics::colour_frame(d.camera_name);
  set_header(m_.header, d.stamp_s, frame_id_);
  m_.stamp_s = d.stamp_s;
  m_.camera_name = c_str(name_);
  m_.camera_index = d.camera_index;
  m_.frame_index = d.frame_index;
  m_.capture_wall_s = capture_wall_s;
  skeletons_.resize(d.skeletons.size());
  for (std::size_t s = 0; s < d.skeletons.size(); ++s) {
    const core::DetectedSkeleton& in = d.skeletons[s];
    msg::Skeleton& out = skeletons_[s];
    out.skeleton_type = 0;
    out.confidence = in.confidence;
    for (int j = 0; j < core::kNumJoints; ++j) {
      const core::DetectedJoint& dj = in.joints[j];
      msg::Joint3D& mj = out.joints[j];
      mj.x = dj.p_camera_m.x();
      mj.y = dj.p_camera_m.y();
      mj.z = dj.p_camera_m.z();
      mj.confidence = dj.confidence;
      mj.valid = dj.valid;
      mj.u_px = dj.uv_px.x();
      mj.v_px = dj.uv_px.y();
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      if (covariance && dj.valid) cov = covariance(dj.p_camera_m);
      for (int k = 0; k < 9; ++k) mj.covariance[k] = cov(k / 3, k % 3);
    }
  }
  point_sequence(m_.skeletons, skeletons_);
  return m_;
}

const msg::SkeletonTrackArray& SkeletonTrackArrayOut::build(const core::io::TrackFrame& f, double capture_wall_s) {
  static char world[] = "world";
  m_.header.stamp = ros_time(f.stamp_s);
  m_.header.frame_id = world;
  m_.stamp_s = f.stamp_s;
  m_.camera_index = f.camera_index;
  m_.frame_index = f.frame_index;
  m_.capture_wall_s = capture_wall_s;
  tracks_.resize(f.tracks.size());
  if (baselines_.size() < f.tracks.size()) baselines_.resize(f.tracks.size());
  for (std::size_t t = 0; t < f.tracks.size(); ++t) {
    const core::TrackEstimate& in = f.tracks[t];
    msg::SkeletonTrack& out = tracks_[t];
    out.id = in.id;
    out.created_s = in.created_s;
    out.last_seen_s = in.last_seen_s;
    out.detections = in.detections;
    out.validated = in.validated;
    out.age_s = in.age_s();
    out.visibility = in.last_seen_s >= in.stamp_s ? 0 : 1;
    out.x = in.centroid_xy_m.x();
    out.y = in.centroid_xy_m.y();
    out.vx = in.centroid_v_xy_mps.x();
    out.vy = in.centroid_v_xy_mps.y();
    out.color = colour_of_id(in.id);
    double confidence = 0.0;
    int present = 0;
    for (int j = 0; j < core::kNumJoints; ++j) {
      const core::JointEstimate& je = in.joints[j];
      msg::JointTrack& mj = out.joints[j];
      mj.present = je.present;
      mj.position = point(je.p_world_m);
      mj.velocity = {je.v_world_mps.x(), je.v_world_mps.y(), je.v_world_mps.z()};
      for (int k = 0; k < 9; ++k) mj.covariance[k] = je.cov_p_m2(k / 3, k % 3);
      mj.confidence = je.confidence;
      mj.last_seen_s = je.last_seen_s;
      if (je.present) {
        confidence += je.confidence;
        ++present;
      }
    }
    out.confidence = present > 0 ? confidence / present : 0.0;
    std::vector<msg::Baseline>& bl = baselines_[t];
    bl.resize(in.baselines.size());
    for (std::size_t b = 0; b < in.baselines.size(); ++b) {
      bl[b].window = in.baselines[b].window;
      for (int j = 0; j < core::kNumJoints; ++j) {
        const core::BaselineJoint& bj = in.baselines[b].joints[j];
        bl[b].joints[j] = {bj.present, point(bj.p_world_m), bj.samples};
      }
    }
    point_sequence(out.baselines, bl);
  }
  point_sequence(m_.tracks, tracks_);
  return m_;
}

const msg::MarkerArray& MarkerArrayOut::build(const std::vector<core::TrackEstimate>& tracks, double stamp_s) {
  // Visualization marker types and actions (visualization_msgs/Marker's constants).
  constexpr int kLineList = 5, kSphereList = 7, kText = 9, kAdd = 0, kDeleteAll = 3;
  const std::size_t n = 1 + 3 * tracks.size();
  markers_.assign(n, msg::Marker{});
  if (points_.size() < n) points_.resize(n);
  texts_.resize(tracks.size());
  for (std::size_t k = 0; k < n; ++k) {
    msg::Marker& m = markers_[k];
    set_header(m.header, stamp_s, frame_id_);
    m.ns = c_str(ns_);
    m.pose.orientation.w = 1.0;
    static char empty[] = "";
    m.text = m.texture_resource = m.mesh_resource = empty;
    m.texture.format = empty;
    m.texture.header.frame_id = empty;
    m.mesh_file.filename = empty;
    points_[k].clear();
  }
  markers_[0].action = kDeleteAll;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const core::TrackEstimate& tr = tracks[t];
    const msg::ColorRGBA colour = colour_of_id(tr.id);
    msg::Marker& joints = markers_[1 + 3 * t];
    msg::Marker& bones = markers_[2 + 3 * t];
    msg::Marker& label = markers_[3 + 3 * t];
    for (msg::Marker* m : {&joints, &bones, &label}) {
      m->id = static_cast<std::int32_t>(3 * tr.id + static_cast<std::uint64_t>(m == &bones) + 2 * (m == &label));
      m->action = kAdd;
      m->color = colour;
    }
    joints.type = kSphereList;
    joints.scale = {0.06, 0.06, 0.06};
    bones.type = kLineList;
    bones.scale = {0.02, 0.0, 0.0};
    label.type = kText;
    label.scale = {0.0, 0.0, 0.15};
    std::vector<msg::Point>& jp = points_[1 + 3 * t];
    for (const core::JointEstimate& j : tr.joints)
      if (j.present) jp.push_back(point(j.p_world_m));
    std::vector<msg::Point>& bp = points_[2 + 3 * t];
    for (const auto& [a, b] : core::kSkeletonBones) {
      const core::JointEstimate& ja = tr.joints[core::index(a)];
      const core::JointEstimate& jb = tr.joints[core::index(b)];
      if (!ja.present || !jb.present) continue;
      bp.push_back(point(ja.p_world_m));
      bp.push_back(point(jb.p_world_m));
    }
    const core::JointEstimate& head = tr.joints[core::index(core::Joint::Head)];
    label.pose.position = head.present ? point(head.p_world_m + Eigen::Vector3d(0, 0, 0.25))
                                       : msg::Point{tr.centroid_xy_m.x(), tr.centroid_xy_m.y(), 2.0};
    texts_[t] = std::to_string(tr.id);
    label.text = c_str(texts_[t]);
  }
  for (std::size_t k = 0; k < n; ++k) point_sequence(markers_[k].points, points_[k]);
  point_sequence(m_.markers, markers_);
  return m_;
}

const msg::GroundTruth& GroundTruthOut::build(const CaptureMeta& c, const std::vector<core::PersonPose>& people) {
  name_ = c.camera_name;
  set_header(m_.header, c.colour_stamp_s, frame_id_);
  m_.stamp_s = c.colour_stamp_s;
  m_.camera_name = c_str(name_);
  m_.camera_index = c.camera_index;
  m_.frame_index = c.frame_index;
  m_.capture_sequence = c.capture_sequence;
  people_.resize(people.size());
  for (std::size_t p = 0; p < people.size(); ++p) {
    people_[p].person_id = people[p].person_id;
    for (int j = 0; j < core::kNumJoints; ++j) people_[p].joints[j] = point(people[p].p_world_m[j]);
  }
  point_sequence(m_.people, people_);
  return m_;
}

const msg::FrameTruth& FrameTruthOut::build(const core::FrameTruth& t, const std::string& frame_id) {
  frame_id_ = frame_id;
  set_header(m_.header, t.stamp_s, frame_id_);
  m_.stamp_s = t.stamp_s;
  m_.camera_index = t.camera_index;
  m_.frame_index = t.frame_index;
  people_.resize(t.people.size());
  for (std::size_t p = 0; p < t.people.size(); ++p) {
    const core::PersonView& in = t.people[p];
    msg::PersonView& out = people_[p];
    out.person_id = in.person_id;
    for (int j = 0; j < core::kNumJoints; ++j) {
      out.p_world_m[j] = point(in.p_world_m[j]);
      out.p_colour_m[j] = point(in.p_colour_m[j]);
      out.uv_colour_px[2 * j] = in.uv_colour_px[j].x();
      out.uv_colour_px[2 * j + 1] = in.uv_colour_px[j].y();
      out.uv_depth_px[2 * j] = in.uv_depth_px[j].x();
      out.uv_depth_px[2 * j + 1] = in.uv_depth_px[j].y();
      out.visibility[j] = static_cast<std::uint8_t>(in.visibility[j]);
    }
    out.mask_area_px = in.mask_area_px;
  }
  point_sequence(m_.people, people_);
  m_.instance_colour = t.instance_colour.empty() ? msg::Image{} : instance_.build(t.instance_colour, t.stamp_s, frame_id_);
  m_.part_colour = t.part_colour.empty() ? msg::Image{} : part_.build(t.part_colour, t.stamp_s, frame_id_);
  static char empty[] = "";
  for (msg::Image* im : {&m_.instance_colour, &m_.part_colour})
    if (im->encoding == nullptr) im->encoding = im->header.frame_id = empty;
  return m_;
}

const msg::TFMessage& TfStaticOut::build(const core::CameraRig& rig, double stamp_s) {
  transforms_.resize(rig.cameras.size());
  child_frames_.resize(rig.cameras.size());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const core::Isometry3& T = rig.cameras[i].T_world_colour;
    const Eigen::Quaterniond q(T.linear());
    child_frames_[i] = topics::colour_frame(rig.cameras[i].name);
    msg::TransformStamped& out = transforms_[i];
    set_header(out.header, stamp_s, world_);
    out.child_frame_id = c_str(child_frames_[i]);
    out.transform.translation = {T.translation().x(), T.translation().y(), T.translation().z()};
    out.transform.rotation = {q.x(), q.y(), q.z(), q.w()};
  }
  point_sequence(m_.transforms, transforms_);
  return m_;
}

// ---- incoming -------------------------------------------------------------------------------

cv::Mat image_of(const msg::Image& m, const std::string& topic) {
  const std::string enc = m.encoding ? m.encoding : "";
  int type = -1;
  if (enc == "bgr8" || enc == "rgb8") type = CV_8UC3;
  else if (enc == "32FC1") type = CV_32FC1;
  else if (enc == "16UC1") type = CV_16UC1;
  else if (enc == "mono8" || enc == "8UC1") type = CV_8UC1;
  else bad(topic, "image encoding '" + enc + "' is not one of bgr8, rgb8, 32FC1, 16UC1, mono8");
  if (m.is_bigendian) bad(topic, "big-endian image data is not supported");
  const std::size_t elem = CV_ELEM_SIZE(type);
  const std::size_t row = static_cast<std::size_t>(m.width) * elem;
  if (m.step < row || static_cast<std::size_t>(m.step) * m.height != m.data._length)
    bad(topic, "image of " + std::to_string(m.width) + "x" + std::to_string(m.height) + " " + enc + " with step " +
                   std::to_string(m.step) + " does not match its " + std::to_string(m.data._length) + " bytes");
  const cv::Mat view(static_cast<int>(m.height), static_cast<int>(m.width), type, m.data._buffer, m.step);
  cv::Mat out = view.clone();
  if (enc == "rgb8") out.forEach<cv::Vec3b>([](cv::Vec3b& p, const int*) { std::swap(p[0], p[2]); });
  return out;
}

core::Detection detection_of(const msg::SkeletonArray& m, const std::string& topic) {
  core::Detection d;
  require_finite(m.stamp_s, topic, "stamp_s");
  d.stamp_s = m.stamp_s;
  d.camera_name = m.camera_name ? m.camera_name : "";
  d.camera_index = m.camera_index;
  d.frame_index = m.frame_index;
  d.skeletons.resize(m.skeletons._length);
  for (std::uint32_t s = 0; s < m.skeletons._length; ++s) {
    const msg::Skeleton& in = m.skeletons._buffer[s];
    if (in.skeleton_type != 0) bad(topic, "skeleton_type " + std::to_string(in.skeleton_type) + " is not MPI_15 (0)");
    core::DetectedSkeleton& out = d.skeletons[s];
    out.confidence = in.confidence;
    require_finite(in.confidence, topic, "skeletons[].confidence");
    for (int j = 0; j < core::kNumJoints; ++j) {
      const msg::Joint3D& mj = in.joints[j];
      core::DetectedJoint& dj = out.joints[j];
      for (double v : {mj.x, mj.y, mj.z, mj.u_px, mj.v_px, static_cast<double>(mj.confidence)})
        require_finite(v, topic, "skeletons[].joints[] coordinates");
      dj.p_camera_m = {mj.x, mj.y, mj.z};
      dj.uv_px = {mj.u_px, mj.v_px};
      dj.confidence = mj.confidence;
      dj.valid = mj.valid;
    }
  }
  return d;
}

core::io::TrackFrame track_frame_of(const msg::SkeletonTrackArray& m, const std::string& topic) {
  core::io::TrackFrame f;
  require_finite(m.stamp_s, topic, "stamp_s");
  f.stamp_s = m.stamp_s;
  f.camera_index = m.camera_index;
  f.frame_index = m.frame_index;
  f.tracks.resize(m.tracks._length);
  for (std::uint32_t t = 0; t < m.tracks._length; ++t) {
    const msg::SkeletonTrack& in = m.tracks._buffer[t];
    core::TrackEstimate& out = f.tracks[t];
    out.id = in.id;
    out.stamp_s = m.stamp_s;
    out.created_s = in.created_s;
    out.last_seen_s = in.last_seen_s;
    out.detections = in.detections;
    out.validated = in.validated;
    out.centroid_xy_m = {in.x, in.y};
    out.centroid_v_xy_mps = {in.vx, in.vy};
    for (int j = 0; j < core::kNumJoints; ++j) {
      const msg::JointTrack& mj = in.joints[j];
      core::JointEstimate& je = out.joints[j];
      je.present = mj.present;
      je.p_world_m = vec(mj.position);
      je.v_world_mps = {mj.velocity.x, mj.velocity.y, mj.velocity.z};
      for (int k = 0; k < 9; ++k) je.cov_p_m2(k / 3, k % 3) = mj.covariance[k];
      je.confidence = mj.confidence;
      je.last_seen_s = mj.last_seen_s;
    }
    out.baselines.resize(in.baselines._length);
    for (std::uint32_t b = 0; b < in.baselines._length; ++b) {
      const msg::Baseline& mb = in.baselines._buffer[b];
      out.baselines[b].window = mb.window;
      for (int j = 0; j < core::kNumJoints; ++j) {
        core::BaselineJoint& bj = out.baselines[b].joints[j];
        bj.present = mb.joints[j].present;
        bj.p_world_m = vec(mb.joints[j].position);
        bj.samples = mb.joints[j].samples;
      }
    }
  }
  return f;
}

CaptureMeta capture_of(const msg::CaptureInfo& m) {
  CaptureMeta c;
  c.camera_name = m.camera_name ? m.camera_name : "";
  c.camera_index = m.camera_index;
  c.frame_index = m.frame_index;
  c.stamp_s = m.stamp_s;
  c.colour_stamp_s = m.colour_stamp_s;
  c.capture_sequence = m.capture_sequence;
  c.published_wall_s = m.published_wall_s;
  return c;
}

std::vector<core::PersonPose> people_of(const msg::GroundTruth& m) {
  std::vector<core::PersonPose> out(m.people._length);
  for (std::uint32_t p = 0; p < m.people._length; ++p) {
    out[p].person_id = m.people._buffer[p].person_id;
    for (int j = 0; j < core::kNumJoints; ++j) out[p].p_world_m[j] = vec(m.people._buffer[p].joints[j]);
  }
  return out;
}

core::FrameTruth frame_truth_of(const msg::FrameTruth& m, const std::string& topic) {
  core::FrameTruth t;
  require_finite(m.stamp_s, topic, "stamp_s");
  t.stamp_s = m.stamp_s;
  t.camera_index = m.camera_index;
  t.frame_index = m.frame_index;
  t.people.resize(m.people._length);
  for (std::uint32_t p = 0; p < m.people._length; ++p) {
    const msg::PersonView& in = m.people._buffer[p];
    core::PersonView& out = t.people[p];
    out.person_id = in.person_id;
    for (int j = 0; j < core::kNumJoints; ++j) {
      out.p_world_m[j] = vec(in.p_world_m[j]);
      out.p_colour_m[j] = vec(in.p_colour_m[j]);
      out.uv_colour_px[j] = {in.uv_colour_px[2 * j], in.uv_colour_px[2 * j + 1]};
      out.uv_depth_px[j] = {in.uv_depth_px[2 * j], in.uv_depth_px[2 * j + 1]};
      if (in.visibility[j] > static_cast<std::uint8_t>(core::Visibility::SelfOccluded))
        bad(topic, "visibility " + std::to_string(in.visibility[j]) + " is not 0-3");
      out.visibility[j] = static_cast<core::Visibility>(in.visibility[j]);
    }
    out.mask_area_px = in.mask_area_px;
  }
  if (m.instance_colour.data._length > 0) t.instance_colour = image_of(m.instance_colour, topic + " instance_colour");
  if (m.part_colour.data._length > 0) t.part_colour = image_of(m.part_colour, topic + " part_colour");
  return t;
}

core::PinholeCamera camera_of(const msg::CameraInfo& m) {
  core::PinholeCamera c;
  c.width_px = static_cast<int>(m.width);
  c.height_px = static_cast<int>(m.height);
  c.fx_px = m.k[0];
  c.cx_px = m.k[2];
  c.fy_px = m.k[4];
  c.cy_px = m.k[5];
  if (m.d._length >= 5)
    c.distortion = {m.d._buffer[0], m.d._buffer[1], m.d._buffer[2], m.d._buffer[3], m.d._buffer[4]};
  return c;
}

}  // namespace mvskel::network
