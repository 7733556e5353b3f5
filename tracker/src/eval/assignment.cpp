#include "eval/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mvskel::eval {
namespace {

// Shortest augmenting paths with row/column potentials (Kuhn 1955, Munkres 1957, in the
// compact form of Jonker & Volgenant). Requires rows <= cols and a dense finite matrix.
// Returns col_of_row.
std::vector<int> solve_dense(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays; index 0 is the virtual start column.
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> row_of_col(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    row_of_col[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = row_of_col[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of_col[j0] != 0);
    do {
      const int j1 = way[j0];
      row_of_col[j0] = row_of_col[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col_of_row(n, -1);
  for (int j = 1; j <= m; ++j)
    if (row_of_col[j] != 0) col_of_row[row_of_col[j] - 1] = j - 1;
  return col_of_row;
}

}  // namespace

std::vector<std::pair<int, int>> min_cost_assignment(const Eigen::MatrixXd& cost) {
  std::vector<std::pair<int, int>> pairs;
  if (cost.rows() == 0 || cost.cols() == 0) return pairs;
  const bool transpose = cost.rows() > cost.cols();
  Eigen::MatrixXd a = transpose ? Eigen::MatrixXd(cost.transpose()) : cost;

  // Forbidden pairs get a cost l such that taking one of them and the best allowed edge r - 1
  // times costs more than the worst allowed edge r times: l > (2r - 1) c with all allowed costs
  // in [-c, c]. So the optimum first maximises the number of allowed pairs.
  double c = 0.0;
  bool any_allowed = false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (std::isfinite(a.data()[i])) {
      c = std::max(c, std::abs(a.data()[i]));
      any_allowed = true;
    }
  if (!any_allowed) return pairs;
  const double r = static_cast<double>(std::min(a.rows(), a.cols()));
  const double forbidden = 2.0 * r * c + 1.0;
  Eigen::MatrixXd dense = a;
  for (Eigen::Index i = 0; i < dense.size(); ++i)
    if (!std::isfinite(dense.data()[i])) dense.data()[i] = forbidden;

  const std::vector<int> col_of_row = solve_dense(dense);
  for (int i = 0; i < static_cast<int>(col_of_row.size()); ++i) {
    const int j = col_of_row[i];
    if (j < 0 || !std::isfinite(a(i, j))) continue;
    pairs.emplace_back(transpose ? j : i, transpose ? i : j);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace mvskel::eval
