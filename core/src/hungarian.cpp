#include "mvskel/core/hungarian.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mvskel::core {

double HungarianSolver::solve(std::span<const double> cost, int rows, int cols, std::span<int> row_to_col) {
  if (rows < 0 || cols < 0 || cost.size() < static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) ||
      row_to_col.size() < static_cast<std::size_t>(rows))
    throw std::invalid_argument("HungarianSolver::solve: buffer sizes do not match rows x cols");
  std::fill(row_to_col.begin(), row_to_col.begin() + rows, -1);
  if (rows == 0 || cols == 0) return 0.0;

  // Forbidden pairs become a finite "big M" large enough that one more forbidden pair always costs
  // more than any difference in allowed costs: M > hi + (k - 1)(hi - lo), k = min(rows, cols).
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols); ++i) {
    const double c = cost[i];
    if (std::isnan(c) || c == -std::numeric_limits<double>::infinity())
      throw std::invalid_argument("HungarianSolver::solve: NaN or -inf cost");
    if (c != kForbidden) {
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  }
  if (lo > hi) return 0.0;  // everything forbidden
  const bool transposed = rows > cols;
  const int n = transposed ? cols : rows;  // the side that is fully assigned
  const int m = transposed ? rows : cols;
  const double big = hi + (n + 1) * (hi - lo + 1.0);
  const auto a = [&](int i, int j) {  // 1-based, i in [1, n], j in [1, m]
    const double c = transposed ? cost[static_cast<std::size_t>(j - 1) * cols + (i - 1)]
                                : cost[static_cast<std::size_t>(i - 1) * cols + (j - 1)];
    return c == kForbidden ? big : c;
  };

  const std::size_t m1 = static_cast<std::size_t>(m) + 1;
  u_.assign(static_cast<std::size_t>(n) + 1, 0.0);
  v_.assign(m1, 0.0);
  p_.assign(m1, 0);
  way_.assign(m1, 0);
  minv_.resize(m1);
  used_.resize(m1);
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= n; ++i) {
    // Grow a shortest-path tree from row i over the reduced costs until it reaches a free column,
    // then flip the augmenting path. p_[j]: row matched to column j (0 = free); column 0 is the root.
    p_[0] = i;
    int j0 = 0;
    std::fill(minv_.begin(), minv_.end(), inf);
    std::fill(used_.begin(), used_.end(), 0);
    do {
      used_[j0] = 1;
      const int i0 = p_[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used_[j]) continue;
        const double reduced = a(i0, j) - u_[i0] - v_[j];
        if (reduced < minv_[j]) {
          minv_[j] = reduced;
          way_[j] = j0;
        }
        if (minv_[j] < delta) {
          delta = minv_[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used_[j]) {
          u_[p_[j]] += delta;
          v_[j] -= delta;
        } else {
          minv_[j] -= delta;
        }
      }
      j0 = j1;
    } while (p_[j0] != 0);
    do {
      const int j1 = way_[j0];
      p_[j0] = p_[j1];
      j0 = j1;
    } while (j0 != 0);
  }

  double total = 0.0;
  for (int j = 1; j <= m; ++j) {
    const int i = p_[j];
    if (i == 0) continue;
    const int r = transposed ? j - 1 : i - 1;
    const int c = transposed ? i - 1 : j - 1;
    const double v = cost[static_cast<std::size_t>(r) * cols + c];
    if (v == kForbidden) continue;
    row_to_col[r] = c;
    total += v;
  }
  return total;
}

void HungarianSolver::reserve(int max_side) {
  const std::size_t n = static_cast<std::size_t>(std::max(max_side, 0)) + 1;
  for (auto* v : {&u_, &v_, &minv_}) v->reserve(n);
  for (auto* v : {&p_, &way_}) v->reserve(n);
  used_.reserve(n);
}

std::vector<int> HungarianSolver::solve(const std::vector<double>& cost, int rows, int cols) {
  std::vector<int> out(static_cast<std::size_t>(std::max(rows, 0)), -1);
  solve(std::span<const double>(cost), rows, cols, std::span<int>(out));
  return out;
}

}  // namespace mvskel::core
