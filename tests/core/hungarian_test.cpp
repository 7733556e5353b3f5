#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mvskel/core/hungarian.hpp"
#include "mvskel/core/random.hpp"
#include "support/alloc_counter.hpp"

namespace mvskel::core {
namespace {

struct Score {
  int assigned = 0;
  double cost = 0.0;
};

// Exhaustive search over every injective map from the smaller side into the larger: the best
// score has the most allowed pairs, then the least cost.
Score brute_force(const std::vector<double>& c, int rows, int cols) {
  const bool t = rows > cols;
  const int n = t ? cols : rows, m = t ? rows : cols;
  const auto at = [&](int i, int j) { return t ? c[j * cols + i] : c[i * cols + j]; };
  Score best{-1, 0.0};
  std::vector<int> cols_perm(m);
  std::iota(cols_perm.begin(), cols_perm.end(), 0);
  // Permutations of m; the first n entries are the assignment (duplicates of the tail are harmless).
  do {
    Score s;
    for (int i = 0; i < n; ++i) {
      const double v = at(i, cols_perm[i]);
      if (v == kForbidden) continue;
      ++s.assigned;
      s.cost += v;
    }
    if (s.assigned > best.assigned || (s.assigned == best.assigned && s.cost < best.cost)) best = s;
  } while (std::next_permutation(cols_perm.begin(), cols_perm.end()));
  return best;
}

std::vector<double> random_matrix(Rng& rng, int rows, int cols, int style, double p_inf) {
  std::vector<double> c(static_cast<std::size_t>(rows * cols));
  for (double& v : c) {
    if (rng.bernoulli(p_inf)) {
      v = kForbidden;
    } else if (style == 0) {
      v = static_cast<double>(rng.below(4));  // many ties
    } else if (style == 1) {
      v = rng.uniform(-10.0, 10.0);
    } else {
      v = rng.uniform(0.0, 1.0) * std::pow(10.0, rng.uniform(-3.0, 3.0));  // wide dynamic range
    }
  }
  if (rows > 0 && rng.bernoulli(0.1)) {  // a row with nothing allowed
    const int r = static_cast<int>(rng.below(static_cast<std::uint64_t>(rows)));
    for (int j = 0; j < cols; ++j) c[r * cols + j] = kForbidden;
  }
  return c;
}

TEST(Hungarian, EqualsBruteForceOnRandomRectangularMatricesWithTiesAndInfinities) {
  Rng rng(2024);
  HungarianSolver solver;
  int checked = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const int rows = 1 + static_cast<int>(rng.below(7));
    const int cols = 1 + static_cast<int>(rng.below(7));
    const int style = static_cast<int>(rng.below(3));
    const double p_inf = std::array<double, 4>{0.0, 0.2, 0.5, 0.85}[rng.below(4)];
    const auto c = random_matrix(rng, rows, cols, style, p_inf);
    const std::vector<int> a = solver.solve(c, rows, cols);
    ASSERT_EQ(a.size(), static_cast<std::size_t>(rows));
    Score got;
    std::vector<char> used(cols, 0);
    for (int r = 0; r < rows; ++r) {
      if (a[r] < 0) continue;
      ASSERT_LT(a[r], cols);
      ASSERT_FALSE(used[a[r]]) << "column assigned twice";
      used[a[r]] = 1;
      const double v = c[r * cols + a[r]];
      ASSERT_NE(v, kForbidden) << "forbidden pair assigned";
      ++got.assigned;
      got.cost += v;
    }
    const Score want = brute_force(c, rows, cols);
    ASSERT_EQ(got.assigned, want.assigned) << "trial " << trial << " " << rows << "x" << cols;
    ASSERT_NEAR(got.cost, want.cost, 1e-9 * std::max(1.0, std::abs(want.cost))) << "trial " << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 6000);
}

TEST(Hungarian, ReturnsTheAssignedTotal) {
  HungarianSolver solver;
  const std::vector<double> c{4, 1, 3, 2, 0, 5, 3, 2, 2};
  std::vector<int> a(3);
  const double total = solver.solve(c, 3, 3, a);
  EXPECT_DOUBLE_EQ(total, 5.0);  // 1 + 2 + 2: (0,1), (1,0), (2,2)
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
}

TEST(Hungarian, EmptyAndAllForbiddenMatricesAssignNothing) {
  HungarianSolver solver;
  EXPECT_TRUE(solver.solve(std::vector<double>{}, 0, 3).empty());
  EXPECT_EQ(solver.solve(std::vector<double>{}, 2, 0), (std::vector<int>{-1, -1}));
  EXPECT_EQ(solver.solve(std::vector<double>(6, kForbidden), 2, 3), (std::vector<int>{-1, -1}));
}

TEST(Hungarian, RejectsNaNAndMinusInfinity) {
  HungarianSolver solver;
  EXPECT_THROW(solver.solve(std::vector<double>{1.0, std::nan("")}, 1, 2), std::invalid_argument);
  EXPECT_THROW(solver.solve(std::vector<double>{-kForbidden}, 1, 1), std::invalid_argument);
}

TEST(Hungarian, DoesNotAllocateAfterWarmUp) {
  HungarianSolver solver;
  Rng rng(5);
  const auto big = random_matrix(rng, 20, 20, 1, 0.3);
  std::vector<int> a(20);
  solver.solve(big, 20, 20, a);  // warm-up at the largest size
  std::vector<std::vector<double>> inputs;
  for (int i = 0; i < 50; ++i) inputs.push_back(random_matrix(rng, 1 + i % 20, 1 + (i * 7) % 20, 1, 0.3));
  const std::size_t before = test::allocations();
  for (int i = 0; i < 50; ++i) solver.solve(inputs[i], 1 + i % 20, 1 + (i * 7) % 20, a);
  EXPECT_EQ(test::allocations(), before);
}

}  // namespace
}  // namespace mvskel::core
