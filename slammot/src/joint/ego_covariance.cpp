#include "slammot/joint/ego_covariance.hpp"

#include <cmath>
#include <deque>
#include <limits>

#include <ceres/covariance.h>
#include <Eigen/Cholesky>

#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/marginal_prior_factor.hpp"

namespace slammot {
namespace {

JointConfig chainConfig(JointConfig c) {
  c.marginalize_ego_keyframes = true;
  c.window_keyframes = 2;
  return c;
}

}  // namespace

std::optional<Matrix6d> egoBlockCovariance(ceres::Problem& problem, const double* ego_block) {
  if (!problem.HasParameterBlock(ego_block) || problem.IsParameterBlockConstant(ego_block)) return std::nullopt;
  ceres::Covariance::Options options;
  options.num_threads = 1;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks{{ego_block, ego_block}};
  if (!covariance.Compute(blocks, &problem)) return std::nullopt;
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> P;
  if (!covariance.GetCovarianceBlockInTangentSpace(ego_block, ego_block, P.data())) return std::nullopt;
  if (!P.allFinite()) return std::nullopt;
  return Matrix6d(P);
}

double egoNees(const Eigen::Isometry3d& T_world_est, const Eigen::Isometry3d& T_world_true,
               const Matrix6d& covariance) {
  const EgoPoseBlock est = toEgoPoseBlock(T_world_est);
  const EgoPoseBlock truth = toEgoPoseBlock(T_world_true);
  const MarginalBlock b{nullptr, MarginalBlockKind::kEgoPose, kEgoPoseSize};
  Eigen::Matrix<double, 6, 1> e;
  marginalBlockMinus(b, truth.data(), est.data(), e.data());
  const Eigen::LLT<Matrix6d> llt(0.5 * (covariance + covariance.transpose()));
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return e.dot(llt.solve(e));
}

std::pair<double, double> chiSquareMeanBand(int n, int dof) {
  // Wilson-Hilferty: (X/k)^(1/3) ~ N(1 - 2/(9k), 2/(9k)) for X ~ chi^2(k), k = n dof.
  const double k = static_cast<double>(n) * dof;
  const double s = std::sqrt(2.0 / (9.0 * k));
  const double m = 1.0 - 2.0 / (9.0 * k);
  const double z = 1.959963984540054;
  const auto quantile = [&](double zz) { return k * std::pow(m + zz * s, 3.0); };
  return {quantile(-z) / n, quantile(z) / n};
}

bool covarianceDue(const JointConfig& config, int keyframe_serial) {
  return config.covariance_every_n_keyframes > 0 && keyframe_serial % config.covariance_every_n_keyframes == 0;
}

OdometryChainCovariance::OdometryChainCovariance(const JointConfig& config)
    : config_(config), window_(chainConfig(config), 2) {}

std::optional<Matrix6d> OdometryChainCovariance::add(const OdometryResult& odometry, int frame_index,
                                                     const Eigen::Isometry3d& T_world_ego_predicted) {
  const EgoAnchor a = window_.addOdometry(odometry, frame_index, T_world_ego_predicted);
  window_.prune(std::deque<WindowFrame>{});
  if (!a.new_keyframe || !covarianceDue(config_, a.keyframe_serial)) return std::nullopt;
  ceres::Problem problem;
  window_.addToProblem(problem);
  return egoBlockCovariance(problem, a.block);
}

}  // namespace slammot
