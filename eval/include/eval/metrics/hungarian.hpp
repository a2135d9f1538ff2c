#pragma once
// Minimum-cost rectangular assignment (Hungarian method, shortest augmenting paths with
// potentials, O(n^2 m)). Own implementation; used by every matching step of the evaluator.
// It is deliberately not shared with the tracker's assignment (slammot/tracking/hungarian.hpp):
// the scorer must not share code with what it scores, so a bug in one cannot hide in the other.

#include <vector>

#include <Eigen/Core>

namespace slammot::eval {

/// Assigns every row to a distinct column (or every column to a distinct row when there are more
/// rows than columns) minimising the summed cost. Returns, per row, its column or -1 when the row
/// is left out (only possible when rows > cols). Costs must be finite.
std::vector<int> solveAssignment(const Eigen::MatrixXd& cost);

}  // namespace slammot::eval
