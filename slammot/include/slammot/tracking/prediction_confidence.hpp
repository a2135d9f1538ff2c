#pragma once
// Prediction confidence c_pre (Eq. 1 and 7), read as an exponential filter (docs/method.md):
//   predicted (Eq. 1):  c_hat_k = c_{k-1} - alpha c_{k-1} = (1 - alpha) c_{k-1}
//   matched   (Eq. 7):  c_k = c_hat_k + alpha c_det,k
//   missed:             c_k = c_hat_k
//   new track (Eq. 7 first case): c = 1.
// After n misses from c = 1: c = (1 - alpha)^n; on a steady stream of c_det it tends to c_det.

namespace slammot {

inline constexpr double kNewTrackConfidence = 1.0;

/// Eq. 1: the confidence a track carries into frame k before association.
double predictConfidence(double c_prev, double alpha);
/// Eq. 7 (second case): update of a matched track, c_det clamped to [0, 1].
double matchedConfidence(double c_hat, double c_det, double alpha);

}  // namespace slammot
