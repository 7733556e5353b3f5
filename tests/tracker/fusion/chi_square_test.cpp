#include <gtest/gtest.h>

#include <cmath>

#include "mvskel/tracker/fusion/chi_square.hpp"

namespace mvskel::tracker::fusion {
namespace {

TEST(ChiSquare, QuantilesMatchPublishedTables) {
  // NIST/SEMATECH e-Handbook 1.3.6.7.4 (upper critical values), more digits from R's qchisq.
  EXPECT_NEAR(chi_square_quantile(0.999, 2), 13.815510557964274, 1e-9);  // = -2 ln(0.001)
  EXPECT_NEAR(chi_square_quantile(0.999, 4), 18.466826952903151, 1e-9);
  EXPECT_NEAR(chi_square_quantile(0.99, 3), 11.344866730144373, 1e-9);
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.841458820694124, 1e-9);
  EXPECT_NEAR(chi_square_quantile(0.5, 10), 9.341817765591963, 1e-9);
  EXPECT_NEAR(chi_square_quantile(0.05, 5), 1.145476226061769, 1e-9);
  EXPECT_NEAR(chi_square_quantile(0.9999, 3), 21.107513, 1e-5);
}

TEST(ChiSquare, TwoDofHasClosedForm) {
  for (double p : {0.1, 0.5, 0.9, 0.99, 0.999999})
    EXPECT_NEAR(chi_square_quantile(p, 2), -2.0 * std::log1p(-p), 1e-10 * (1 - 2 * std::log1p(-p)));
}

TEST(ChiSquare, CdfInvertsQuantile) {
  for (int dof = 1; dof <= 30; ++dof)
    for (double p = 0.01; p < 1.0; p += 0.0371) EXPECT_NEAR(chi_square_cdf(chi_square_quantile(p, dof), dof), p, 1e-12);
}

TEST(ChiSquare, RejectsOutsideDomain) {
  EXPECT_THROW(chi_square_quantile(0.0, 2), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(1.0, 2), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(0.5, 0), std::invalid_argument);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
