#pragma once
// The object graph's solve (paper Sec. III-E): solver options and association rounds, shared by
// the tracking-only FactorGraphTracker and the joint backend. Each round builds a fresh problem,
// solves it, then lets the window re-pick each track's max-mixture component and take doubly
// claimed detections away; the rounds stop when nothing changed or after max_association_rounds.

#include <functional>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include "slammot/tracking/object_window.hpp"

namespace slammot {

/// Options of every solve of the object and joint graphs: sparse Cholesky, one thread, silent.
ceres::Solver::Options objectGraphSolverOptions(int max_iterations);

/// How a round's solve went.
enum class RoundVerdict {
  kAccepted,  ///< Re-associate; another round while the associations change.
  kRedo,      ///< Rejected, retry differently: re-associate and redo the round (not counted).
  kFinal,     ///< Rejected: re-associate and stop.
};

struct AssociationRoundHooks {
  /// Adds the round's blocks and residuals; false: nothing to solve, the rounds stop.
  std::function<bool(ceres::Problem&)> build;
  /// Solves the built problem with the given options.
  std::function<RoundVerdict(const ceres::Solver::Options&, ceres::Problem&)> solve;
  /// Optional: called on the last round after re-association, while its problem still exists.
  std::function<void(ceres::Problem&)> on_last_round;
};

struct AssociationRoundsResult {
  double solve_ms = 0.0;  ///< Time spent in `solve`, all rounds.
  int solve_rounds = 0;   ///< Solves run, redone rounds included.
};

/// Up to max(1, max_association_rounds) rounds of build, solve, window.resolveAssociations().
AssociationRoundsResult runAssociationRounds(ObjectWindow& window, int solver_max_iterations,
                                             int max_association_rounds,
                                             const AssociationRoundHooks& hooks);

}  // namespace slammot
