#pragma once
// Robust ICP of a scan against the voxel-hash map (Gauss-Newton with IRLS), point-to-plane where
// the neighbour's voxel is planar, point-to-point where it is scattered or barely seen, and no
// term where it is a line (one ring of a single scan: point-to-point there is biased by the ring
// pattern, which moves with the sensor).
//
// For source point s (ego frame) at the estimate T, p = T s, nearest map point q within tau, and
// the left update about the sensor position o = T.translation(), T <- Tr(o) exp(delta) Tr(-o) T
// (delta = [rho; phi]), and lever arm l = p - o:
//   point-to-point: r = p - q,          J = [I, -[l]x]
//   point-to-plane: r = n^T (p - c),    J = [n^T, (l x n)^T]   (voxel plane: normal n, centroid c)
// weight w = (kappa^2 / (kappa^2 + |r|^2))^2 (Geman-McClure IRLS, w(0) = 1), and the step solves
//   (sum w J^T J + Lambda) delta = -(sum w J^T r + Lambda r_prior)
// with Lambda, r_prior the constant-velocity prior (see motion_prior_weight).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "slammot/odometry/odometry_result.hpp"
#include "slammot/odometry/voxel_hash_map.hpp"

namespace slammot {

struct IcpOptions {
  int max_iterations = 100;
  double convergence_tolerance = 1e-4;  ///< |delta| (m, rad) below which it stops.
  int min_correspondences = 30;
  double max_correspondence_m = 1.0;  ///< tau.
  double kernel_m = 0.3;              ///< kappa.
  bool point_to_plane = true;         ///< Use voxel planes where planar.
  /// After converging, refine with tau = min(tau, fine_max_correspondence_m) and kappa =
  /// fine_kernel_m when that is smaller: a wide kernel captures a poor start, a narrow one keeps
  /// residuals from the wrong surface (a ground point near a wall) from biasing the result.
  double fine_kernel_m = 0.1;  ///< 0 = no refinement.
  double fine_max_correspondence_m = 0.5;
  /// Information of the prior on the predicted pose, as a fraction of the correspondence count:
  /// directions constrained by fewer correspondences than this fraction follow the prediction
  /// (0 = off, KISS-ICP).
  double motion_prior_weight = 0.0;
  /// Lever arm turning the rotation prior into the translation scale (m).
  double motion_prior_lever_m = 10.0;
};

enum class IcpStatus { kConverged, kMaxIterations, kTooFewCorrespondences, kNumericalFailure };

struct IcpResult {
  IcpStatus status = IcpStatus::kTooFewCorrespondences;
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();  ///< = T_init unless registered.
  int iterations = 0;
  int inliers = 0;
  /// Covariance of the estimate, right perturbation in the ego frame: Ad(T^-1) s^2 H^-1 Ad(T^-1)^T
  /// with s^2 the weighted residual variance per residual dimension. Zero unless registered.
  Matrix6d covariance_ego = Matrix6d::Zero();
  bool registered() const {
    return status == IcpStatus::kConverged || status == IcpStatus::kMaxIterations;
  }
};

/// `T_world_ego_prior`: the pose the motion prior pulls toward (nullptr: T_world_ego_init).
IcpResult alignScanToMap(const std::vector<Eigen::Vector3f>& source_ego, const VoxelHashMap& map,
                         const Eigen::Isometry3d& T_world_ego_init, const IcpOptions& options,
                         const Eigen::Isometry3d* T_world_ego_prior = nullptr);

/// Adjoint of T for twists ordered [rho; phi]: Ad(T) = [R, [t]x R; 0, R].
Matrix6d adjointSE3(const Eigen::Isometry3d& T);

}  // namespace slammot
