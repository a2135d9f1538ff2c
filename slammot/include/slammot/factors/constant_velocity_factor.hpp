#pragma once
// Object velocity factor, Eq. 12 (constant velocity over a short step):
//   e_v(V_{k-1}, V_k) = V_{k-1} - V_k,   V = (v, omega)
// Whitened: r = Sigma_v^{-1/2} e_v, Sigma_v from the speed / turn-rate random walks.
// Parameter blocks: V_{k-1} (2), V_k (2); residual 2.

#include <ceres/autodiff_cost_function.h>
#include <Eigen/Core>

namespace slammot {

class ConstantVelocityFactor {
 public:
  explicit ConstantVelocityFactor(const Eigen::Matrix2d& sqrt_information)
      : sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* velocity_prev, const T* velocity_curr, T* residual) const {
    Eigen::Matrix<T, 2, 1> e;
    e(0) = velocity_prev[0] - velocity_curr[0];
    e(1) = velocity_prev[1] - velocity_curr[1];
    Eigen::Map<Eigen::Matrix<T, 2, 1>> r(residual);
    r = sqrt_information_.cast<T>() * e;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Matrix2d& sqrt_information) {
    return new ceres::AutoDiffCostFunction<ConstantVelocityFactor, 2, 2, 2>(
        new ConstantVelocityFactor(sqrt_information));
  }

 private:
  Eigen::Matrix2d sqrt_information_;
};

}  // namespace slammot
