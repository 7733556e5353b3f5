#pragma once
// Lens distortion for the renderer: GL draws an ideal pinhole image, slightly larger than the
// real one when the lens is barrel-distorted, and each pixel of the real (distorted) image takes
// its value from where its ray lands in the ideal image, by the Brown model of core/camera.hpp.
// Labels and the surface attributes are taken nearest-neighbour (never blended across an edge);
// depth is the rendered triangle's plane evaluated on the pixel's exact ray, so it stays the true
// z of the hit point; colour is interpolated bilinearly.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "mvskel/core/camera.hpp"
#include "mvskel/sim/render/rendered_view.hpp"

namespace mvskel::sim::render {

// Throws InputError naming `what` (the camera) if the image size is empty or absurd, or the
// focal lengths or principal point are not finite and positive.
void validate_camera(const core::PinholeCamera& camera, const std::string& what);
bool same_intrinsics(const core::PinholeCamera& a, const core::PinholeCamera& b);

// Where one output pixel takes its values from.
struct LensLookup {
  std::int32_t source;  // index of the nearest ideal pixel
  float x, y;           // the output pixel's exact undistorted ray (X/Z, Y/Z)
};

struct LensResampler {
  core::PinholeCamera output;   // the real camera, distortion included
  core::PinholeCamera ideal;    // what GL renders: no distortion, same fx, fy, shifted centre, larger size
  bool identity = false;  // no distortion: ideal == output and pixel i is pixel i
  std::vector<LensLookup> lookup;    // per output pixel, row-major
  cv::Mat colour_map1, colour_map2;  // cv::remap maps (fixed point) for the bilinear colour remap
};

// Precomputes the maps for one camera (done once per distinct intrinsics). margin_px of extra
// ideal pixels around the region the lens sees keep nearest and bilinear lookups inside.
// Throws InputError if the lens model cannot be inverted over the image (undistort then
// distort does not return to the pixel) or would need an ideal image over 4x the real one.
LensResampler make_lens_resampler(const core::PinholeCamera& camera, const std::string& what, int margin_px = 2);

// Depth pass buffers of the ideal image (RGBA32F plane + z, RGBA16UI instance, part, cos, albedo)
// -> the distorted DepthView. Output Mats are (re)allocated only if their size or type differs.
void resample_depth_view(const LensResampler& lens, const float* plane, const std::uint16_t* labels, DepthView& out);

// Colour pass buffers (BGRA8 image, RGBA32F plane + z, RG16UI instance and part) -> ColourView.
// `scratch` holds the remapped BGRA image between calls.
void resample_colour_view(const LensResampler& lens, const cv::Mat& bgra, const float* plane,
                          const std::uint16_t* labels, cv::Mat& scratch, ColourView& out);

}  // namespace mvskel::sim::render
