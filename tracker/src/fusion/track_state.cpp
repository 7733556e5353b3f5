#include "fusion/track_state.hpp"

#include "mvskel/tracker/fusion/chi_square.hpp"

namespace mvskel::tracker::fusion {

FusionGates FusionGates::of(const FusionSettings& s) {
  FusionGates g;
  g.association = chi_square_quantile(s.association.gate_probability, 2);
  if (s.joint_filter.outlier_gate_probability > 0.0) {
    g.joint = chi_square_quantile(s.joint_filter.outlier_gate_probability, 3);
    g.joint_bearing = chi_square_quantile(s.joint_filter.outlier_gate_probability, 2);
  }
  if (s.joint_filter.noise.depth_gate_probability > 0.0)
    g.depth = chi_square_quantile(s.joint_filter.noise.depth_gate_probability, 1);
  if (s.joint_filter.left_right_gate_probability > 0.0)
    for (std::size_t n = 1; n < g.left_right.size(); ++n)
      g.left_right[n] = chi_square_quantile(s.joint_filter.left_right_gate_probability, 3 * static_cast<int>(n));
  g.max_output_var_m2 = s.joint_filter.max_output_sigma_m * s.joint_filter.max_output_sigma_m;
  return g;
}

}  // namespace mvskel::tracker::fusion
