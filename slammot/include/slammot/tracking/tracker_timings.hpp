#pragma once
// Per-frame timing of the tracker's stages.

namespace slammot {

struct TrackerTimings {
  double association_ms = 0.0;  ///< Prediction, factor building, conflict resolution, management.
  double solve_ms = 0.0;        ///< Ceres solves (all association rounds); 0 for ab3dmot.
  int solve_rounds = 0;
};

}  // namespace slammot
