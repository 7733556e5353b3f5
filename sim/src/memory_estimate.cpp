// The memory estimate of a simulator run (memory_estimate.hpp).
#include "mvskel/sim/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <unistd.h>

#include "render/lens_resampler.hpp"
#include "thread_counts.hpp"

namespace mvskel::sim {
namespace {

// Bytes per pixel of one view's buffers in a renderer (renderer.cpp, lens_resampler.hpp):
//   ideal image (GL draws it, slightly larger than the real one under a barrel lens):
//     depth pass:  RGBA32F + RGBA16UI targets, depth buffer (16 + 8 + 4), readback plane + labels (16 + 8)
//     colour pass: RGBA8 + RGBA32F + RG16UI targets, depth buffer (4 + 16 + 4 + 4), readback
//                  plane + labels + BGRA (16 + 4 + 4)
//   real image: the lens lookup (12), DepthView z, cos, albedo, instance, part (4 + 4 + 4 + 2 + 1);
//               ColourView BGR, z, instance, part (3 + 4 + 2 + 1), remap maps and scratch (6 + 4)
constexpr double kDepthIdealBytesPerPx = 52, kDepthRealBytesPerPx = 27;
constexpr double kColourIdealBytesPerPx = 52, kColourRealBytesPerPx = 32;
// One delivered capture: colour BGR, registered depth, colour instance and part labels (3 + 4 + 2
// + 1) per colour pixel; measured depth, instance, part (4 + 2 + 1) per depth pixel.
constexpr double kCaptureColourBytesPerPx = 10, kCaptureDepthBytesPerPx = 7;
// The process without any camera: measured as the peak RSS of a one-camera 64x48 render
// (docs/renderer.md, "Memory").
constexpr std::uint64_t kBaseBytes = 160ull << 20;

// Pixels of the ideal image GL draws for this camera: the bounding box of where the image
// border's undistorted rays land, plus the resampler's margin (the exact size comes from
// make_lens_resampler, which maps every pixel: too slow for a check of an 8192x8192 camera).
double ideal_pixels(const core::PinholeCamera& c) {
  const double real = static_cast<double>(c.width_px) * c.height_px;
  if (c.distortion.is_zero()) return real;
  double u_min = 0, u_max = c.width_px - 1.0, v_min = 0, v_max = c.height_px - 1.0;
  const int steps = 64;
  for (int i = 0; i <= steps; ++i) {
    const double u = (c.width_px - 1.0) * i / steps, v = (c.height_px - 1.0) * i / steps;
    for (const Eigen::Vector2d& uv : {Eigen::Vector2d(u, 0), Eigen::Vector2d(u, c.height_px - 1.0),
                                      Eigen::Vector2d(0, v), Eigen::Vector2d(c.width_px - 1.0, v)}) {
      const Eigen::Vector2d ideal = core::undistort_pixel(c, uv);
      if (!ideal.allFinite()) continue;
      u_min = std::min(u_min, ideal.x());
      u_max = std::max(u_max, ideal.x());
      v_min = std::min(v_min, ideal.y());
      v_max = std::max(v_max, ideal.y());
    }
  }
  const double margin = 2;
  const double w = std::min(4.0 * c.width_px, u_max - u_min + 2 * margin + 1);
  const double h = std::min(4.0 * c.height_px, v_max - v_min + 2 * margin + 1);
  return std::max(real, w * h);
}

double pixels(const core::PinholeCamera& c) { return static_cast<double>(c.width_px) * c.height_px; }

}  // namespace

MemoryEstimate estimate_memory(const scene::Scene& scene, int simulator_threads, int writer_threads) {
  if (simulator_threads < 0 || writer_threads < -1)
    throw std::invalid_argument("estimate_memory: thread counts must be >= 0 (writers: >= -1)");
  MemoryEstimate e;
  e.base_bytes = kBaseBytes;
  // A renderer keeps one set of buffers per distinct intrinsics, for each of the two passes.
  std::vector<core::PinholeCamera> depth_models, colour_models;
  double largest_capture = 0;
  for (const scene::SceneCamera& cam : scene.cameras) {
    const auto seen = [](const std::vector<core::PinholeCamera>& models, const core::PinholeCamera& c) {
      return std::any_of(models.begin(), models.end(), [&](const core::PinholeCamera& m) { return render::same_intrinsics(m, c); });
    };
    if (!seen(depth_models, cam.calib.depth)) depth_models.push_back(cam.calib.depth);
    if (!seen(colour_models, cam.calib.colour)) colour_models.push_back(cam.calib.colour);
    largest_capture = std::max(largest_capture, kCaptureColourBytesPerPx * pixels(cam.calib.colour) +
                                                    kCaptureDepthBytesPerPx * pixels(cam.calib.depth));
  }
  double renderer = 0;
  for (const core::PinholeCamera& c : depth_models) renderer += kDepthIdealBytesPerPx * ideal_pixels(c) + kDepthRealBytesPerPx * pixels(c);
  for (const core::PinholeCamera& c : colour_models)
    renderer += kColourIdealBytesPerPx * ideal_pixels(c) + kColourRealBytesPerPx * pixels(c);
  e.renderer_bytes = static_cast<std::uint64_t>(renderer);
  e.capture_bytes = static_cast<std::uint64_t>(largest_capture);

  // Alive at once: one being built per worker and those queued ahead of next() (none with one
  // thread), the caller's, and per writer thread the queued and the one being encoded.
  e.workers = detail::resolve_thread_count(simulator_threads);
  e.captures_in_flight = e.workers == 1 ? 1 : e.workers * (1 + static_cast<int>(detail::kCapturesAheadPerWorker));
  e.captures_in_flight += 1;
  if (writer_threads >= 0) {
    const int writers = detail::resolve_thread_count(writer_threads);
    if (writers > 1) e.captures_in_flight += writers * (1 + static_cast<int>(detail::kCapturesQueuedPerWriter));
  }
  return e;
}

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
}

}  // namespace mvskel::sim
