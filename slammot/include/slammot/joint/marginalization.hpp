#pragma once
// The Schur-complement step of marginal_prior_factor.hpp: given the factors that touch the blocks
// to drop (the Markov blanket), linearise them at the blocks' current values and fold what they
// said into a MarginalPrior on the blocks that remain. Constant blocks are known exactly: they
// contribute no columns (a factor between a constant and a kept block becomes a prior on the
// kept one). Loss functions are not supported (the joint graph's ego factors have none).

#include <optional>
#include <vector>

#include <ceres/cost_function.h>

#include "slammot/factors/marginal_prior_factor.hpp"

namespace slammot {

/// A factor of the Markov blanket: its cost function (not owned) and its parameter blocks.
struct MarginalFactor {
  const ceres::CostFunction* cost = nullptr;
  std::vector<double*> blocks;
};

struct MarginalizationBlock {
  MarginalBlock block;
  bool drop = false;      ///< Marginalised out (else kept and carried by the prior).
  bool constant = false;  ///< Held fixed: no columns (neither dropped nor kept).
};

/// Eigenvalues of H* below relative_eps * max eigenvalue are dropped (no information there).
/// Every block of every factor must be listed in `blocks`. Returns nullopt when the factors say
/// nothing about the kept blocks (rank 0, or none kept). Throws std::invalid_argument on a block
/// missing from `blocks` or a factor that fails to evaluate.
std::optional<MarginalPrior> marginalize(const std::vector<MarginalFactor>& factors,
                                         const std::vector<MarginalizationBlock>& blocks,
                                         double relative_eps = 1e-12);

}  // namespace slammot
