#pragma once
// Association gate from the track's covariance. Eq. 7 gates c_pre ||.||^2 with the detection's
// Sigma_j alone: a fixed distance for a confident detection (~2.5 sigma of Gamma at c_det -> 1)
// however long the track has coasted, and a wide one for a low-confidence detection (Sigma_j grows
// with (1 - c_det) beta, so clutter metres away passes). Here the innovation e of the track's
// prediction is tested against S = Gamma + P_prior, the same for every detection whatever its
// confidence, with a penalty -2 ln c_det (the mixture's normalisation of Eq. 5 in the gate: a
// detection the detector doubts has to lie closer):
//   max(c_pre, c_min) e^T S^-1 e - 2 ln c_det < gate_chi2                           (Eq. 7')
// P_prior = P_post + P_pred(tau): the track's covariance after its last update (a Kalman-style
// fusion of its prior with the Sigma_j of the detection it took, so a track fed with doubted
// detections stays uncertain) plus the CTRV random walks (tracker_config.hpp) over the time tau
// since then, along and across the heading (speed error integrates into the along-track
// position, heading and turn-rate errors into the cross-track position):
//   P_along  = q_xy tau + q_v tau^3 / 3
//   P_across = q_xy tau + v^2 (q_yaw tau^3 / 3 + q_omega tau^5 / 20)
//   P_z = q_z tau,   P_yaw = q_yaw tau + q_omega tau^3 / 3
// with the horizontal sigmas capped at s_max + a_sigma tau^2 / 2 along and across the heading
// (tracker_config.hpp): the turn-rate random walk is a stiffness of the window, not a physical
// bound (it alone gives a 20 m/s track a 7 m cross-track sigma after 12 frames, and such gates
// fed ghost tracks on clutter), while a bounded acceleration is what a coasting car can do.

#include <Eigen/Core>

#include "slammot/core/detection.hpp"
#include "slammot/tracking/track.hpp"
#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

/// Caps of the along- and cross-track sigma [m] after a coast of tau_s.
struct GateSigmaCaps {
  double along_m;
  double across_m;
};
GateSigmaCaps gateSigmaCaps(const ClassModel& model, double tau_s);

/// P_pred of (x, y, z, yaw) in the world frame for a coast of tau_s at speed_mps and heading
/// yaw_rad; the along- and cross-track sigmas capped.
Eigen::Matrix4d ctrvPredictionCovariance(const CtrvNoiseConfig& noise, double tau_s,
                                         double speed_mps, double yaw_rad,
                                         const GateSigmaCaps& caps);

/// The same under the constant-velocity model: an isotropic horizontal position error from the
/// position and the (vx, vy) random walks, capped by the larger cap; yaw by its random walk alone.
Eigen::Matrix4d cvPredictionCovariance(const CtrvNoiseConfig& noise, double tau_s,
                                       const GateSigmaCaps& caps);

/// P_prior of the track at its current (predicted) state, world frame, horizontal sigmas capped.
Eigen::Matrix4d trackPriorCovariance(const TrackerConfig& config, const Track& track);

/// Sigma_j of a detection (ego frame of ego_block, double[7]) rotated into the world frame.
Eigen::Matrix4d detectionCovarianceWorld(const TrackerConfig& config,
                                         const Detection& detection_ego, const double* ego_block);

/// A spatial pre-gate that changes no association (a flood of detections costs a distance each,
/// not a 4x4 solve): Eq. 7' admits a detection only when c_gate e^T S^-1 e < chi2 (the
/// -2 log c_det term is >= 0), and e^T S^-1 e >= |e|^2 / trace(S), trace(S) = trace(Gamma) +
/// trace(P_prior). So a detection whose centre is farther from the track than
/// sqrt(chi2 / c_gate (trace(Gamma) + trace(P_prior))) is outside the gate. Returns chi2 / c_gate
/// (with a rounding margin).
double predictionGateScale(const TrackerConfig& config, const Track& track);

/// trace of Gamma of the class model of `cls` (it does not depend on the ray direction).
double detectorNoiseTrace(const TrackerConfig& config, ObjectClass cls);

/// (P_prior^-1 + Sigma^-1)^-1: the track's covariance after taking a detection of covariance Sigma.
Eigen::Matrix4d fusedCovariance(const Eigen::Matrix4d& P_prior, const Eigen::Matrix4d& Sigma);

/// The left side of Eq. 7' between the track's current (predicted) state and detection_ego
/// (in the frame of ego_block, double[7]); the detection's yaw is flipped by pi if it opposes the
/// track's heading (as in its perception component).
double predictionGateCost(const TrackerConfig& config, const Track& track,
                          const Detection& detection_ego, const double* ego_block);

}  // namespace slammot
