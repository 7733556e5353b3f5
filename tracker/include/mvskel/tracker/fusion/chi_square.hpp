#pragma once
// Chi-square distribution, computed (not tabled): the association gate is chi_square_quantile(p,
// dof) for a named probability p. The original passed p itself (0.999) as the gate.
namespace mvskel::tracker::fusion {

// Regularised lower incomplete gamma function P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0.
double regularised_gamma_p(double a, double x);

// P(X <= x) for X ~ chi^2(dof).
double chi_square_cdf(double x, int dof);

// The x with chi_square_cdf(x, dof) = p, for p in (0, 1) and dof >= 1; to ~1e-12 relative.
// Throws std::invalid_argument outside that domain.
double chi_square_quantile(double p, int dof);

}  // namespace mvskel::tracker::fusion
