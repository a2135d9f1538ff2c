#pragma once
// Object motion factor, Eq. 11:
//   e_mov(O_{k-1}, O_k, V_{k-1}) = f(O_{k-1}, V_{k-1}, dT) - O_k
// with f the CTRV propagation (ctrv.hpp). The yaw row is wrapped: atan2(sin d, cos d), smooth with
// derivative 1. Whitened: r = Sigma_mov^{-1/2} e_mov, Sigma_mov from the CTRV process noise.
// Parameter blocks: O_{k-1} (4), V_{k-1} (2), O_k (4); residual 4. With `constant_velocity`, f is
// the holonomic cvPropagate (V = (vx, vy)) instead: the same residual, another reading of V.

#include <ceres/autodiff_cost_function.h>
#include <Eigen/Core>

#include "slammot/tracking/ctrv.hpp"

namespace slammot {

class CtrvMotionFactor {
 public:
  CtrvMotionFactor(double dt_s, const Eigen::Matrix4d& sqrt_information, bool constant_velocity)
      : dt_s_(dt_s), sqrt_information_(sqrt_information), constant_velocity_(constant_velocity) {}

  template <typename T>
  bool operator()(const T* pose_prev, const T* velocity_prev, const T* pose_curr,
                  T* residual) const {
    T predicted[4];
    propagateMotion(constant_velocity_, pose_prev, velocity_prev, dt_s_, predicted);
    Eigen::Matrix<T, 4, 1> e;
    e(0) = predicted[0] - pose_curr[0];
    e(1) = predicted[1] - pose_curr[1];
    e(2) = predicted[2] - pose_curr[2];
    const T d_yaw = predicted[3] - pose_curr[3];
    e(3) = atan2(sin(d_yaw), cos(d_yaw));
    Eigen::Map<Eigen::Matrix<T, 4, 1>> r(residual);
    r = sqrt_information_.cast<T>() * e;
    return true;
  }

  static ceres::CostFunction* Create(double dt_s, const Eigen::Matrix4d& sqrt_information,
                                     bool constant_velocity = false) {
    return new ceres::AutoDiffCostFunction<CtrvMotionFactor, 4, 4, 2, 4>(
        new CtrvMotionFactor(dt_s, sqrt_information, constant_velocity));
  }

 private:
  double dt_s_;
  Eigen::Matrix4d sqrt_information_;
  bool constant_velocity_;
};

}  // namespace slammot
