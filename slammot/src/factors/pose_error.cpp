#include "slammot/factors/pose_error.hpp"

#include <Eigen/Cholesky>

namespace slammot {

Eigen::Matrix<double, 6, 6> poseSqrtInformation(const Eigen::Matrix<double, 6, 6>& Sigma,
                                                double floor_translation_m,
                                                double floor_rotation_rad,
                                                double fallback_translation_m,
                                                double fallback_rotation_rad) {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  Vector6d floor_sigma;
  floor_sigma << Eigen::Vector3d::Constant(floor_translation_m),
      Eigen::Vector3d::Constant(floor_rotation_rad);
  Vector6d fallback_sigma;
  fallback_sigma << Eigen::Vector3d::Constant(fallback_translation_m),
      Eigen::Vector3d::Constant(fallback_rotation_rad);
  const Matrix6d fallback = fallback_sigma.cwiseInverse().asDiagonal();
  if (!Sigma.allFinite()) return fallback;
  Matrix6d S = 0.5 * (Sigma + Sigma.transpose());
  S.diagonal() += floor_sigma.cwiseAbs2();
  const Eigen::LLT<Matrix6d> llt(S);  // S = L L^T  ->  S^-1 = L^-T L^-1
  if (llt.info() != Eigen::Success) return fallback;
  const Matrix6d L_inv = llt.matrixL().solve(Matrix6d::Identity());
  if (!L_inv.allFinite()) return fallback;
  return L_inv;
}

}  // namespace slammot
