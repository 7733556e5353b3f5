#pragma once
// The per-pixel depth measurement pass of SensorModel (sensor_model.cpp validates and seeds it).
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "mvskel/sim/render/rendered_view.hpp"
#include "mvskel/sim/sensor/sensor_params.hpp"
#include "sensor/depth_rows.hpp"

namespace mvskel::sim::sensor::detail {

struct DepthPassKeys {
  std::uint64_t pixels = 0;    // per-pixel bits: lateral, axial, dropout ramps
  std::uint64_t flying = 0;    // per-source-pixel bits: mixed pixel decision and weight
  std::uint64_t holes = 0;     // seed of the random-hole positions
  std::uint64_t clusters = 0;  // seed of the clustered holes
};

// Theta-dependent factor of Fankhauser's axial model, theta^2 / (pi/2 - theta)^2, with theta
// capped at 89 deg; exact (the pass evaluates it with a polynomial acos, pixel_model.hpp).
double incidence_factor(double cos_incidence);

// out: CV_32FC1, allocated by the caller at view.depth_m's size. `path` only picks the
// instruction set (the frame is byte-identical on every path; tests compare them).
void measure_depth_pass(const DepthNoiseParams& params, double fx_px, const render::DepthView& view,
                        const DepthPassKeys& keys, cv::Mat& out, SimdPath path = SimdPath::Best);

}  // namespace mvskel::sim::sensor::detail
