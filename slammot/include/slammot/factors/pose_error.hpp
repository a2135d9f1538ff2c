#pragma once
// Error between a measured and an estimated pose, the shared core of the odometry factor (Eq. 9)
// and the gauge prior (Eq. 13, e_p). With T_est = T_meas exp(delta), delta = [rho; phi] a right
// perturbation (translation first, as slammot::expSE3 and OdometryResult's covariances):
//   T_meas^-1 T_est = (R_m^T R_e,  R_m^T (t_e - t_m))
//   e = [ R_m^T (t_e - t_m) ;  2 vec(q_m^-1 q_e) ]        (q_m^-1 q_e taken with w >= 0)
// To first order e = delta: the translation of exp(delta) is V(phi) rho = rho + O(|phi||rho|), and
// q(exp(phi)) = [cos(|phi|/2); sin(|phi|/2) phi/|phi|], whose vector part doubled is phi +
// O(|phi|^3). So e is whitened by the covariance of delta as given: r = Sigma^-1/2 e.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace slammot {

/// e of the header for double or ceres::Jet.
template <typename T>
Eigen::Matrix<T, 6, 1> poseError(const Eigen::Quaterniond& q_meas, const Eigen::Vector3d& t_meas,
                                 const Eigen::Quaternion<T>& q_est,
                                 const Eigen::Matrix<T, 3, 1>& t_est) {
  const Eigen::Quaternion<T> q_meas_inv = q_meas.conjugate().cast<T>();
  Eigen::Quaternion<T> dq = q_meas_inv * q_est;
  if (dq.w() < T(0.0)) dq.coeffs() = -dq.coeffs();  // same rotation, the short way round
  Eigen::Matrix<T, 6, 1> e;
  e.template head<3>() = q_meas_inv * (t_est - t_meas.cast<T>());
  e.template tail<3>() = T(2.0) * dq.vec();
  return e;
}

/// S (lower triangular) with S^T S = Sigma^-1 (so ||S e||^2 = e^T Sigma^-1 e), after adding
/// diag(floor^2) to Sigma; the fallback sigmas replace a non-finite or non-SPD Sigma.
Eigen::Matrix<double, 6, 6> poseSqrtInformation(const Eigen::Matrix<double, 6, 6>& Sigma,
                                                double floor_translation_m,
                                                double floor_rotation_rad,
                                                double fallback_translation_m,
                                                double fallback_rotation_rad);

}  // namespace slammot
