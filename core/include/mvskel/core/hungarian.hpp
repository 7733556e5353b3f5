#pragma once
// Optimal assignment (Hungarian / Munkres, Kuhn 1955) for rectangular cost matrices, as Algorithm 1
// line 13 of the paper uses it. O(n^2 m) for n = min(rows, cols), m = max(rows, cols), by the
// shortest-augmenting-path form with row/column potentials (Jonker & Volgenant style).
#include <limits>
#include <span>
#include <vector>

namespace mvskel::core {

inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

// A solver owns its workspace, so after the first call of a given size it never allocates.
class HungarianSolver {
 public:
  // `cost` is row-major, rows x cols; an entry of +inf (kForbidden) means the pair may not be
  // assigned. The result maximises the number of allowed pairs and, among assignments with that
  // many, minimises their total cost. row_to_col must have `rows` entries; it receives the column
  // of each row or -1. Returns the total cost of the assigned pairs. NaN or -inf entries are an
  // std::invalid_argument (a cost that compares as nothing is a bug upstream).
  double solve(std::span<const double> cost, int rows, int cols, std::span<int> row_to_col);

  // Sizes the workspace for matrices up to max_side x max_side, so even the first solve of such a
  // size does not allocate.
  void reserve(int max_side);

  // Convenience for tests and tools: allocates the result.
  std::vector<int> solve(const std::vector<double>& cost, int rows, int cols);

 private:
  std::vector<double> u_, v_, minv_;
  std::vector<int> p_, way_;
  std::vector<char> used_;
};

}  // namespace mvskel::core
