#include "slammot/tracking/association_rounds.hpp"

#include <algorithm>
#include <chrono>

#include "slammot/core/stopwatch.hpp"

namespace slammot {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

ceres::Solver::Options objectGraphSolverOptions(int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

AssociationRoundsResult runAssociationRounds(ObjectWindow& window, int solver_max_iterations,
                                             int max_association_rounds,
                                             const AssociationRoundHooks& hooks) {
  const ceres::Solver::Options options = objectGraphSolverOptions(solver_max_iterations);
  const int max_rounds = std::max(1, max_association_rounds);
  AssociationRoundsResult out;
  for (int round = 0; round < max_rounds; ++round) {
    ceres::Problem problem;
    if (!hooks.build(problem)) break;
    const auto t_solve = Clock::now();
    const RoundVerdict verdict = hooks.solve(options, problem);
    out.solve_ms += msSince(t_solve);
    ++out.solve_rounds;
    if (verdict == RoundVerdict::kRedo) {
      window.resolveAssociations();  // drops the factor pointers before `problem` goes away
      --round;
      continue;
    }
    const bool changed = window.resolveAssociations();  // before `problem` goes away
    const bool stop = !changed || verdict == RoundVerdict::kFinal;
    if ((stop || round + 1 >= max_rounds) && hooks.on_last_round) hooks.on_last_round(problem);
    if (stop) break;
  }
  return out;
}

}  // namespace slammot
