#include "metrics/assignment.hpp"

#include <algorithm>
#include <cmath>

#include "mvskel/core/hungarian.hpp"

namespace mvskel::eval::metrics {

// The fusion's solver (hungarian.hpp) already maximises the number of allowed pairs and then
// minimises their cost; the evaluator only adds its convention that NaN and -inf mark forbidden
// pairs too (py-motmetrics writes NaN for a pair beyond the distance threshold).
std::vector<std::pair<int, int>> min_cost_assignment(const Eigen::MatrixXd& cost) {
  std::vector<std::pair<int, int>> pairs;
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  if (rows == 0 || cols == 0) return pairs;
  std::vector<double> row_major(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double c = cost(i, j);
      row_major[static_cast<std::size_t>(i) * cols + j] = std::isfinite(c) ? c : core::kForbidden;
    }
  const std::vector<int> col_of_row = core::HungarianSolver().solve(row_major, rows, cols);
  for (int i = 0; i < rows; ++i)
    if (col_of_row[static_cast<std::size_t>(i)] >= 0) pairs.emplace_back(i, col_of_row[static_cast<std::size_t>(i)]);
  return pairs;  // sorted by row
}

}  // namespace mvskel::eval::metrics
