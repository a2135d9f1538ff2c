#pragma once
// Ego motion constraint between consecutive keyframes, Eq. 9:
//   e_odo(X_{k*-1}, X_{k*}) = T_{k*-1}^{k*} X_{k*-1} - X_{k*}
// read on SE(3): the estimated relative pose X_{k*-1}^-1 X_{k*} against the odometry's T_prevkf_kf,
//   e = poseError(T_prevkf_kf, X_{k*-1}^-1 X_{k*})          (pose_error.hpp)
// with X^-1 Y = (R_X^T R_Y, R_X^T (t_Y - t_X)). Whitened by the odometry's covariance of
// T_prevkf_kf (right perturbation in the later keyframe's frame): r = Sigma_odo^-1/2 e, r ~ N(0,
// I). Parameter blocks: X_{k*-1} (7), X_{k*} (7), each t (3) + Eigen quaternion xyzw (4)
// (ego_pose_block.hpp, with makeEgoPoseManifold()). Residual 6.

#include <ceres/autodiff_cost_function.h>
#include <Eigen/Geometry>

#include "slammot/factors/pose_error.hpp"

namespace slammot {

class OdometryFactor {
 public:
  OdometryFactor(const Eigen::Isometry3d& T_prevkf_kf,
                 const Eigen::Matrix<double, 6, 6>& sqrt_information)
      : q_meas_(Eigen::Quaterniond(T_prevkf_kf.rotation()).normalized()),
        t_meas_(T_prevkf_kf.translation()),
        sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* pose_prev, const T* pose_curr, T* residual) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_prev(pose_prev);
    const Eigen::Map<const Eigen::Quaternion<T>> q_prev(pose_prev + 3);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_curr(pose_curr);
    const Eigen::Map<const Eigen::Quaternion<T>> q_curr(pose_curr + 3);
    const Eigen::Quaternion<T> q_prev_inv = q_prev.conjugate();
    const Eigen::Quaternion<T> q_rel = q_prev_inv * q_curr;
    const Eigen::Matrix<T, 3, 1> t_rel = q_prev_inv * (t_curr - t_prev);
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = sqrt_information_.cast<T>() * poseError(q_meas_, t_meas_, q_rel, t_rel);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Isometry3d& T_prevkf_kf,
                                     const Eigen::Matrix<double, 6, 6>& sqrt_information) {
    return new ceres::AutoDiffCostFunction<OdometryFactor, 6, 7, 7>(
        new OdometryFactor(T_prevkf_kf, sqrt_information));
  }

 private:
  Eigen::Quaterniond q_meas_;
  Eigen::Vector3d t_meas_;
  Eigen::Matrix<double, 6, 6> sqrt_information_;
};

}  // namespace slammot
