#include "slammot/joint/ego_covariance.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <ceres/crs_matrix.h>
#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>

#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/marginal_prior_factor.hpp"

namespace slammot {
namespace {

JointConfig chainConfig(JointConfig c) {
  c.marginalize_ego_keyframes = true;
  c.window_keyframes = 2;
  return c;
}

/// The blocks the covariance is over: free ones in at least one residual, in the order the
/// residuals were added (GetParameterBlocks would give address order).
std::vector<double*> activeBlocks(ceres::Problem& problem) {
  std::vector<ceres::ResidualBlockId> residuals;
  problem.GetResidualBlocks(&residuals);
  std::unordered_set<const double*> seen;
  std::vector<double*> in_residual, active;
  for (ceres::ResidualBlockId r : residuals) {
    problem.GetParameterBlocksForResidualBlock(r, &in_residual);
    for (double* block : in_residual)
      if (!problem.IsParameterBlockConstant(block) && seen.insert(block).second)
        active.push_back(block);
  }
  return active;
}

/// sum_b (J_b X)^T (S_b - c I) (J_b X) over the noise's residual blocks (rows of J in `order`),
/// c the whitened residual variance of every other block.
Eigen::MatrixXd sandwichTerm(
    const ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& order,
    const std::vector<ResidualNoise>& noise, double c,
    const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>>& J,
    const Eigen::MatrixXd& X) {
  Eigen::MatrixXd extra = Eigen::MatrixXd::Zero(X.cols(), X.cols());
  if (noise.empty()) return extra;
  std::unordered_map<ceres::ResidualBlockId, Eigen::Index> row;
  Eigen::Index offset = 0;
  for (ceres::ResidualBlockId r : order) {
    row[r] = offset;
    offset += problem.GetCostFunctionForResidualBlock(r)->num_residuals();
  }
  for (const ResidualNoise& n : noise) {
    const auto it = row.find(n.residual);
    if (it == row.end()) continue;
    const Eigen::MatrixXd Y = J.middleRows(it->second, 6) * X;
    extra += Y.transpose() * (n.S - c * Matrix6d::Identity()) * Y;
  }
  return extra;
}

}  // namespace

std::optional<Matrix6d> egoBlockCovariance(ceres::Problem& problem, const double* ego_block) {
  return egoBlockCovariances(problem, {ego_block}).front();
}

std::vector<std::optional<Matrix6d>> egoBlockCovariances(ceres::Problem& problem,
                                                         const std::vector<const double*>& blocks,
                                                         const std::vector<ResidualNoise>& noise,
                                                         double unlisted_scale) {
  std::vector<std::optional<Matrix6d>> out(blocks.size());
  // P = [(J^T J)^-1]_ego with J the tangent-space Jacobian at the solution. ceres::Covariance
  // computes the same but orders its columns by parameter-block address, which made the NEES
  // change in its last bits between identical runs; here the columns keep the problem's order.
  ceres::Problem::EvaluateOptions options;
  std::vector<int> column(blocks.size(), -1);
  int columns = 0;
  for (double* block : activeBlocks(problem)) {
    for (std::size_t k = 0; k < blocks.size(); ++k)
      if (block == blocks[k]) column[k] = columns;
    options.parameter_blocks.push_back(block);
    columns += problem.ParameterBlockTangentSize(block);
  }
  const int wanted =
      static_cast<int>(std::count_if(column.begin(), column.end(), [](int c) { return c >= 0; }));
  problem.GetResidualBlocks(&options.residual_blocks);  // rows in this order (noise rows below)
  ceres::CRSMatrix crs;
  if (wanted == 0 || !problem.Evaluate(options, nullptr, nullptr, nullptr, &crs)) return out;
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> J(
      crs.num_rows, crs.num_cols, static_cast<Eigen::Index>(crs.values.size()), crs.rows.data(),
      crs.cols.data(), crs.values.data());
  const Eigen::SparseMatrix<double> H = (J.transpose() * J).pruned();
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
  if (ldlt.info() != Eigen::Success) return out;
  const Eigen::VectorXd D = ldlt.vectorD();
  // Rank deficient where ceres' QR would say so (its min_reciprocal_condition_number, 1e-14).
  if (D.minCoeff() <= 1e-14 * D.maxCoeff()) return out;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(columns, 6 * static_cast<Eigen::Index>(blocks.size()));
  for (std::size_t k = 0; k < blocks.size(); ++k)
    if (column[k] >= 0) E.block<6, 6>(column[k], 6 * static_cast<Eigen::Index>(k)).setIdentity();
  const Eigen::MatrixXd X = ldlt.solve(E);
  const Eigen::MatrixXd extra =
      sandwichTerm(problem, options.residual_blocks, noise, unlisted_scale, J, X);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (column[k] < 0) continue;
    const Eigen::Index c = 6 * static_cast<Eigen::Index>(k);
    const Matrix6d P = unlisted_scale * X.block<6, 6>(column[k], c) + extra.block<6, 6>(c, c);
    if (P.allFinite()) out[k] = Matrix6d(0.5 * (P + P.transpose()));
  }
  return out;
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
  return config.covariance_every_n_keyframes > 0 &&
         keyframe_serial % config.covariance_every_n_keyframes == 0;
}

OdometryChainCovariance::OdometryChainCovariance(const JointConfig& config)
    : config_(config), window_(chainConfig(config), 2, /*calibrated_weights=*/true) {}

std::optional<Matrix6d> OdometryChainCovariance::add(
    const OdometryResult& odometry, int frame_index,
    const Eigen::Isometry3d& T_world_ego_predicted) {
  const EgoAnchor a = window_.addOdometry(odometry, frame_index, T_world_ego_predicted);
  window_.prune(std::deque<WindowFrame>{});
  if (!a.new_keyframe || !covarianceDue(config_, a.keyframe_serial)) return std::nullopt;
  ceres::Problem problem;
  window_.addToProblem(problem);
  return egoBlockCovariance(problem, a.block);
}

}  // namespace slammot
