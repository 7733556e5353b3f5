#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "metrics/assignment.hpp"
#include "mvskel/core/random.hpp"

namespace mvskel::eval::metrics {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Best (pair count, -cost) over all injective maps of the smaller side, by enumeration.
std::pair<int, double> brute_force(const Eigen::MatrixXd& c) {
  const bool t = c.rows() > c.cols();
  const Eigen::MatrixXd a = t ? Eigen::MatrixXd(c.transpose()) : c;
  std::vector<int> cols(a.cols());
  std::iota(cols.begin(), cols.end(), 0);
  int best_n = -1;
  double best_cost = 0;
  do {
    int n = 0;
    double cost = 0;
    for (int i = 0; i < a.rows(); ++i)
      if (std::isfinite(a(i, cols[i]))) {
        ++n;
        cost += a(i, cols[i]);
      }
    if (n > best_n || (n == best_n && cost < best_cost - 1e-12)) {
      best_n = n;
      best_cost = cost;
    }
  } while (std::next_permutation(cols.begin(), cols.end()));
  return {best_n, best_cost};
}

TEST(MinCostAssignment, PicksTheCheaperDiagonal) {
  Eigen::MatrixXd c(2, 2);
  c << 1, 0.5, 0.3, 1;
  const auto p = min_cost_assignment(c);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], std::make_pair(0, 1));
  EXPECT_EQ(p[1], std::make_pair(1, 0));
}

TEST(MinCostAssignment, PrefersMorePairsOverCheaperOnes) {
  // Taking (0,0) alone costs 0.1; the two-pair solution (0,1)+(1,0) costs 20 but pairs more.
  Eigen::MatrixXd c(2, 2);
  c << 0.1, 10, 10, kNaN;
  const auto p = min_cost_assignment(c);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], std::make_pair(0, 1));
  EXPECT_EQ(p[1], std::make_pair(1, 0));
}

TEST(MinCostAssignment, EmptyAndAllForbidden) {
  EXPECT_TRUE(min_cost_assignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_TRUE(min_cost_assignment(Eigen::MatrixXd::Constant(2, 3, kNaN)).empty());
}

TEST(MinCostAssignment, MatchesBruteForceOnRandomRectangularMatrices) {
  core::Rng rng(11);
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = 1 + static_cast<int>(rng.below(5)), cols = 1 + static_cast<int>(rng.below(5));
    Eigen::MatrixXd c(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        c(i, j) = rng.bernoulli(0.3) ? kNaN : rng.uniform(-5, 5);
    const auto pairs = min_cost_assignment(c);
    int n = 0;
    double cost = 0;
    std::vector<int> used_rows, used_cols;
    for (auto [i, j] : pairs) {
      ASSERT_TRUE(std::isfinite(c(i, j)));
      used_rows.push_back(i);
      used_cols.push_back(j);
      ++n;
      cost += c(i, j);
    }
    std::sort(used_cols.begin(), used_cols.end());
    ASSERT_EQ(std::adjacent_find(used_rows.begin(), used_rows.end()), used_rows.end());
    ASSERT_EQ(std::adjacent_find(used_cols.begin(), used_cols.end()), used_cols.end());
    const auto [best_n, best_cost] = brute_force(c);
    ASSERT_EQ(n, best_n) << "trial " << trial;
    ASSERT_NEAR(cost, best_cost, 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace mvskel::eval::metrics
