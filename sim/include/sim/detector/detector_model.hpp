#pragma once
// The emulator's closed-form pieces (docs/simulation.md), kept apart from its random state so that
// tests can compare measured statistics against them.

#include <cstdint>

#include <Eigen/Core>

#include "sim/detector/detector_profile.hpp"

namespace slammot::sim {

/// p_det = recall_max * sigmoid(k (log(n+1) - log(n50+1))) * (1 - drop (1 - vf)); 0 when n <= 0
/// or the range exceeds max_range_m.
double detectionProbability(const DetectorProfile& profile, int points_on_object,
                            double visible_fraction, double range_m);

/// 1-sigma centre noise of an object at horizontal range `range_m`, in ray coordinates.
struct CenterSigmas {
  double along_m = 0.0;
  double across_m = 0.0;
  double z_m = 0.0;
};
CenterSigmas centerSigmas(const DetectorProfile& profile, double range_m, double visible_fraction);

/// 1-sigma size noise (length, width, height) for an object of the given size at `range_m`.
struct SizeSigmas {
  double length_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;
};
SizeSigmas sizeSigmas(const DetectorProfile& profile, double range_m, double visible_fraction,
                      double length_m, double width_m, double height_m);

/// Small-yaw 1-sigma (flips are separate).
double yawSigma(const DetectorProfile& profile, double range_m, double visible_fraction);

/// Deterministic part of the latent score logit of a true detection (noise is added by the caller).
double latentScoreMean(const DetectorProfile& profile, double iou_with_gt, int points_on_object);

/// Two-state on/off Markov chain with a given stationary "off" share and mean off-run length.
/// Transition probabilities per frame: P(on->off) = a, P(off->on) = b = 1/mean_run,
/// a = rate b / (1 - rate), so that the stationary off share a / (a + b) equals `off_rate`.
struct OnOffMarkov {
  double p_on_to_off = 0.0;
  double p_off_to_on = 1.0;
};
OnOffMarkov onOffMarkov(double off_rate, double mean_off_run_frames);

double logistic(double x);

/// Whether a sensor-frame centre lies inside the profile's point-cloud scope (always without one).
bool inScope(const DetectorProfile& profile, const Eigen::Vector3d& center_sensor);
double standardNormalCdf(double x);
/// Splitmix64 finaliser: decorrelates per-object seeds built as seed ^ f(id).
std::uint64_t mixSeed(std::uint64_t x);

}  // namespace slammot::sim
