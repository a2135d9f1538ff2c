#pragma once
// A Ceres solve that can be undone (issue 7, robustness): the parameter blocks are saved first;
// when the solve fails, produces non-finite values, or ends at a higher cost than it started, the
// saved values are put back so the frame keeps its predicted / odometry state.

#include <functional>
#include <string>
#include <vector>

#include <ceres/problem.h>
#include <ceres/solver.h>

namespace slammot {

/// Saved values of a set of parameter blocks.
class BlockSnapshot {
 public:
  /// Saves every parameter block of `problem`.
  explicit BlockSnapshot(const ceres::Problem& problem);
  void restore() const;
  /// True when every saved block holds finite values now.
  bool allFinite() const;

 private:
  struct Saved {
    double* block;
    std::vector<double> values;
  };
  std::vector<Saved> saved_;
};

struct GuardedSolveResult {
  bool ok = false;  ///< False: values were restored.
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  std::string reason;  ///< Why it was rejected (empty when ok).
};

/// Extra acceptance test run on the solution: an empty string accepts, anything else is the reason.
using SolutionCheck = std::function<std::string()>;

/// Solves `problem`; rejects (and restores) on solver failure, non-finite parameters or cost,
/// final_cost > initial_cost * max_cost_increase_ratio, or a non-empty answer of `check`.
GuardedSolveResult guardedSolve(const ceres::Solver::Options& options, ceres::Problem& problem,
                                double max_cost_increase_ratio, const SolutionCheck& check = {});

}  // namespace slammot
