#pragma once
// The solver's covariance of an ego keyframe and the normalised estimation error squared (NEES)
// that checks it: with e = x_true [-] x_est in the ego block's tangent (marginal_prior_factor.hpp:
// world-frame translation, then Ceres' EigenQuaternionManifold rotation, whose |d| is half the
// angle) and P the covariance of x_est in the same tangent,
//   NEES = e^T P^-1 e  ~  chi^2(6)  when the estimator is consistent (mean 6).
// The mean of N independent samples times N is chi^2(6N); chiSquareMeanBand gives its two-sided
// 95 % band (Wilson-Hilferty approximation: 2.5 % low at N = 1, < 0.1 % off from N = 100).
//
// OdometryChainCovariance is the batch of an odometry chain through Ceres: the gauge prior and the
// odometry factors of a two-keyframe window that marginalises what leaves it, weighted by the
// odometry's calibrated step covariances; the reference the closed-form model of
// ego_covariance_model.hpp (what `separate` reports) is tested against. The joint graph weights
// its odometry by floors instead (its tuning); its covariance is the sandwich under the reported
// model (egoBlockCovariances with noise), so both report the same model.

#include <optional>
#include <utility>
#include <vector>

#include <ceres/problem.h>
#include <Eigen/Geometry>

#include "slammot/joint/ego_keyframe_window.hpp"
#include "slammot/joint/joint_config.hpp"
#include "slammot/odometry/odometry_result.hpp"

namespace slammot {

/// Covariance (6x6, the block's tangent) of an ego pose block of a solved problem; nullopt when
/// the block is constant or the problem is rank deficient there.
std::optional<Matrix6d> egoBlockCovariance(ceres::Problem& problem, const double* ego_block);
/// The same for several blocks from one factorisation (one entry per block, in order).
/// With `noise`, the sandwich covariance of the estimator whose weights are the problem's while
/// the listed residual blocks' whitened residuals have covariance S (the others c I, c =
/// `unlisted_scale`):
///   P = H^-1 J^T S J H^-1 = c H^-1 + sum_b (J_b H^-1)^T (S_b - c I) (J_b H^-1),  H = J^T J,
/// restricted to the blocks' rows and columns. Used when the solve weights the odometry by floors
/// (the joint graph's tuning) while the odometry's error follows the reported model, and the
/// object factors' by at least Gamma while their real noise is smaller.
std::vector<std::optional<Matrix6d>> egoBlockCovariances(
    ceres::Problem& problem, const std::vector<const double*>& blocks,
    const std::vector<ResidualNoise>& noise = {}, double unlisted_scale = 1.0);

/// e^T P^-1 e of the header; NaN when P is not positive definite.
double egoNees(const Eigen::Isometry3d& T_world_est, const Eigen::Isometry3d& T_world_true,
               const Matrix6d& covariance);

/// [low, high] of the mean of n NEES samples of `dof` degrees of freedom at 95 %.
std::pair<double, double> chiSquareMeanBand(int n, int dof = 6);

/// Due when covariance_every_n_keyframes > 0 and the keyframe serial is a multiple of it.
bool covarianceDue(const JointConfig& config, int keyframe_serial);

class OdometryChainCovariance {
 public:
  explicit OdometryChainCovariance(const JointConfig& config);
  /// Feeds one frame's odometry; on a keyframe that is due, the covariance of its pose.
  std::optional<Matrix6d> add(const OdometryResult& odometry, int frame_index,
                              const Eigen::Isometry3d& T_world_ego_predicted);

 private:
  JointConfig config_;
  EgoKeyframeWindow window_;
};

}  // namespace slammot
