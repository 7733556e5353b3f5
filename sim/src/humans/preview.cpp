// A CPU preview of posed people: z-buffered flat triangles plus the ground-truth skeleton. Not the
// simulator's renderer (that is the OSMesa one); this exists so a person can look at the humans.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "mvskel/core/transform.hpp"
#include "mvskel/sim/humans/human.hpp"
#include "mvskel/sim/humans/preview.hpp"

namespace mvskel::sim::humans {
namespace {

struct Pinhole {
  core::Isometry3 T_camera_world;
  double f, cx, cy;
  bool project(const Eigen::Vector3d& p_world, Eigen::Vector3d& uvz) const {
    const Eigen::Vector3d p = T_camera_world * p_world;
    if (p.z() < 0.05) return false;
    uvz = {f * p.x() / p.z() + cx, f * p.y() / p.z() + cy, p.z()};
    return true;
  }
};

// The 15-joint skeleton's limbs.
constexpr std::array<std::pair<core::Joint, core::Joint>, 14> kLimbs = {{{core::Joint::Head, core::Joint::Neck},
                                                                         {core::Joint::Neck, core::Joint::RShoulder},
                                                                         {core::Joint::RShoulder, core::Joint::RElbow},
                                                                         {core::Joint::RElbow, core::Joint::RWrist},
                                                                         {core::Joint::Neck, core::Joint::LShoulder},
                                                                         {core::Joint::LShoulder, core::Joint::LElbow},
                                                                         {core::Joint::LElbow, core::Joint::LWrist},
                                                                         {core::Joint::Neck, core::Joint::Chest},
                                                                         {core::Joint::Chest, core::Joint::RHip},
                                                                         {core::Joint::RHip, core::Joint::RKnee},
                                                                         {core::Joint::RKnee, core::Joint::RAnkle},
                                                                         {core::Joint::Chest, core::Joint::LHip},
                                                                         {core::Joint::LHip, core::Joint::LKnee},
                                                                         {core::Joint::LKnee, core::Joint::LAnkle}}};

}  // namespace

cv::Mat preview_image(const std::vector<Human>& people, double t_s, const Eigen::Vector3d& eye,
                      const Eigen::Vector3d& target, int width, int height, double hfov_deg) {
  const Pinhole cam{core::look_at(eye, target).inverse(),
                    0.5 * width / std::tan(0.5 * hfov_deg * std::numbers::pi / 180.0), 0.5 * width, 0.5 * height};
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(235, 235, 235));
  cv::Mat zbuf(height, width, CV_32FC1, cv::Scalar(1e9f));

  // Floor grid (1 m), drawn first: the people's triangles cover it.
  for (int i = -5; i <= 5; ++i)
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Vector3d a(i, -5, 0), b(i, 5, 0);
      if (axis) a = {-5.0, double(i), 0.0}, b = {5.0, double(i), 0.0};
      Eigen::Vector3d ua, ub;
      if (cam.project(a, ua) && cam.project(b, ub))
        cv::line(image, {int(ua.x()), int(ua.y())}, {int(ub.x()), int(ub.y())}, cv::Scalar(190, 190, 190), 1, cv::LINE_AA);
    }

  const Eigen::Vector3d light = (eye - target).normalized();
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> uvz;
  std::vector<bool> ok;
  for (const Human& h : people) {
    pose_mesh(h, t_s, mesh);
    uvz.resize(mesh.positions_m.size());
    ok.resize(mesh.positions_m.size());
    for (std::size_t v = 0; v < uvz.size(); ++v) ok[v] = cam.project(mesh.positions_m[v].cast<double>(), uvz[v]);
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      const auto i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
      if (!ok[i0] || !ok[i1] || !ok[i2]) continue;
      const Eigen::Vector3d &a = uvz[i0], &b = uvz[i1], &c = uvz[i2];
      const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      if (area <= 0.0) continue;  // back-facing in image coordinates (y down flips the winding)
      const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
      const int x1 = std::min(width - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
      const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
      const int y1 = std::min(height - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
          const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
          const double w2 = 1.0 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const float z = float(w0 * a.z() + w1 * b.z() + w2 * c.z());
          if (z >= zbuf.at<float>(y, x)) continue;
          zbuf.at<float>(y, x) = z;
          const Eigen::Vector3f n = (w0 * mesh.normals[i0] + w1 * mesh.normals[i1] + w2 * mesh.normals[i2]).normalized();
          const double shade = 0.35 + 0.65 * std::max(0.0, double(n.cast<double>().dot(light)));
          const Rgb8 col = mesh.colours[w0 >= w1 && w0 >= w2 ? i0 : (w1 >= w2 ? i1 : i2)];
          image.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(col.b * shade),
                                                cv::saturate_cast<uchar>(col.g * shade),
                                                cv::saturate_cast<uchar>(col.r * shade));
        }
    }
  }
  // Ground truth on top, whatever occludes it, so it can be compared with the body.
  for (const Human& h : people) {
    const core::PersonPose p = pose_at(h, t_s);
    core::JointArray<Eigen::Vector3d> uv;
    core::JointArray<bool> in{};
    for (int j = 0; j < core::kNumJoints; ++j) in[j] = cam.project(p.p_world_m[j], uv[j]);
    for (const auto& [a, b] : kLimbs)
      if (in[core::index(a)] && in[core::index(b)])
        cv::line(image, {int(uv[core::index(a)].x()), int(uv[core::index(a)].y())},
                 {int(uv[core::index(b)].x()), int(uv[core::index(b)].y())}, cv::Scalar(0, 200, 255), 1, cv::LINE_AA);
    for (int j = 0; j < core::kNumJoints; ++j)
      if (in[j]) cv::circle(image, {int(uv[j].x()), int(uv[j].y())}, 3, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
    for (const auto& q : coco17_at(h, t_s)) {
      Eigen::Vector3d u;
      if (cam.project(q, u)) cv::circle(image, {int(u.x()), int(u.y())}, 1, cv::Scalar(255, 0, 0), cv::FILLED);
    }
  }
  return image;
}

}  // namespace mvskel::sim::humans
