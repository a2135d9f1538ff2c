#include "slammot/joint/solve_guard.hpp"

#include <algorithm>
#include <cmath>

namespace slammot {

BlockSnapshot::BlockSnapshot(const ceres::Problem& problem) {
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  saved_.reserve(blocks.size());
  for (double* b : blocks) {
    const int n = problem.ParameterBlockSize(b);
    saved_.push_back({b, std::vector<double>(b, b + n)});
  }
}

void BlockSnapshot::restore() const {
  for (const Saved& s : saved_) std::copy(s.values.begin(), s.values.end(), s.block);
}

bool BlockSnapshot::allFinite() const {
  for (const Saved& s : saved_) {
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (!std::isfinite(s.block[i])) return false;
    }
  }
  return true;
}

GuardedSolveResult guardedSolve(const ceres::Solver::Options& options, ceres::Problem& problem,
                                double max_cost_increase_ratio, const SolutionCheck& check) {
  const BlockSnapshot snapshot(problem);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  GuardedSolveResult r;
  r.initial_cost = summary.initial_cost;
  r.final_cost = summary.final_cost;
  r.iterations = static_cast<int>(summary.iterations.size());
  if (!summary.IsSolutionUsable()) {
    r.reason = "solver failed: " + summary.message;
  } else if (!std::isfinite(summary.final_cost) || !snapshot.allFinite()) {
    r.reason = "non-finite solution";
  } else if (summary.final_cost > summary.initial_cost * max_cost_increase_ratio) {
    r.reason = "cost increased";
  } else if (check) {
    r.reason = check();
  }
  r.ok = r.reason.empty();
  if (!r.ok) snapshot.restore();
  return r;
}

}  // namespace slammot
