#pragma once
// Prior on the first ego keyframe, e_p(chi_0) of Eq. 13:
//   e_p(X_0) = poseError(X_0_prior, X_0)                        (pose_error.hpp)
// whitened by diag(1/sigma_t, 1/sigma_t, 1/sigma_t, 1/sigma_r, 1/sigma_r, 1/sigma_r).
//
// Why a prior at all (the gauge is fixed on purpose): every other factor is relative (odometry
// between two keyframes, perception between an object and an ego pose, motion between object
// states), so the cost is unchanged by moving the whole world rigidly; the normal equations then
// have a 6-dimensional null space. The prior pins the world frame to where the odometry started
// it (the known start), so estimates stay comparable with the odometry and the ground truth.
// Parameter block: X_0 (7, ego_pose_block.hpp). Residual 6.

#include <ceres/autodiff_cost_function.h>
#include <Eigen/Geometry>

#include "slammot/factors/pose_error.hpp"

namespace slammot {

class EgoPosePriorFactor {
 public:
  EgoPosePriorFactor(const Eigen::Isometry3d& T_world_ego_prior, double sigma_translation_m,
                     double sigma_rotation_rad)
      : q_prior_(Eigen::Quaterniond(T_world_ego_prior.rotation()).normalized()),
        t_prior_(T_world_ego_prior.translation()),
        inv_sigma_t_(1.0 / sigma_translation_m),
        inv_sigma_r_(1.0 / sigma_rotation_rad) {}

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(pose);
    const Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    const Eigen::Matrix<T, 6, 1> e =
        poseError(q_prior_, t_prior_, Eigen::Quaternion<T>(q), Eigen::Matrix<T, 3, 1>(t));
    for (int i = 0; i < 3; ++i) residual[i] = e(i) * inv_sigma_t_;
    for (int i = 3; i < 6; ++i) residual[i] = e(i) * inv_sigma_r_;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Isometry3d& T_world_ego_prior,
                                     double sigma_translation_m, double sigma_rotation_rad) {
    return new ceres::AutoDiffCostFunction<EgoPosePriorFactor, 6, 7>(
        new EgoPosePriorFactor(T_world_ego_prior, sigma_translation_m, sigma_rotation_rad));
  }

 private:
  Eigen::Quaterniond q_prior_;
  Eigen::Vector3d t_prior_;
  double inv_sigma_t_;
  double inv_sigma_r_;
};

}  // namespace slammot
