#pragma once
// Rectangular linear assignment (Kuhn-Munkres with potentials, O(n^2 m)) for the evaluator's
// matchings: the fusion's HungarianSolver with the evaluator's conventions (private to eval).
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace mvskel::eval::metrics {

// Minimum-cost assignment of rows to columns. Entries that are NaN or +-inf are forbidden pairs.
// Among all assignments with the largest number of allowed pairs, returns one of minimum total
// cost (py-motmetrics' convention: it swaps forbidden pairs for a cost too high to pay, see
// lap.add_expensive_edges). Returns the allowed (row, col) pairs, sorted by row.
std::vector<std::pair<int, int>> min_cost_assignment(const Eigen::MatrixXd& cost);

}  // namespace mvskel::eval::metrics
