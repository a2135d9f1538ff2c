#pragma once
// Minimum-cost assignment (Hungarian / Kuhn-Munkres with potentials, O(n^2 m)).

#include <vector>

#include <Eigen/Core>

namespace slammot {

/// For each row of `cost` (rows x cols, any shape), the column assigned to it, or -1 when there
/// are more rows than columns and the row is left out. Minimises the summed cost of the
/// min(rows, cols) assigned pairs. Deterministic for equal costs.
std::vector<int> solveAssignment(const Eigen::MatrixXd& cost);

}  // namespace slammot
