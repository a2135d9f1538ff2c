#include "slammot/joint/marginalization.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "slammot/factors/ego_pose_block.hpp"

namespace slammot {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Column {
  int offset = -1;  ///< -1: constant (no columns).
  const MarginalBlock* block = nullptr;
};

/// d(ambient)/d(tangent) of a block at its current value (Ceres' PlusJacobian).
Eigen::MatrixXd plusJacobian(const MarginalBlock& b) {
  if (b.kind == MarginalBlockKind::kEuclidean) return Eigen::MatrixXd::Identity(b.size, b.size);
  RowMatrix J(kEgoPoseSize, 6);
  makeEgoPoseManifold()->PlusJacobian(b.values, J.data());
  return J;
}

/// Columns: kept blocks first, in the order given, then dropped ones.
std::map<const double*, Column> layColumns(const std::vector<MarginalizationBlock>& blocks,
                                           int* n_keep, int* n_total) {
  std::map<const double*, Column> cols;
  int offset = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (const MarginalizationBlock& b : blocks) {
      if (b.constant) {
        cols[b.block.values] = {-1, &b.block};
      } else if (b.drop == (pass == 1)) {
        cols[b.block.values] = {offset, &b.block};
        offset += b.block.tangentSize();
      }
    }
    if (pass == 0) *n_keep = offset;
  }
  *n_total = offset;
  return cols;
}

/// H = sum J^T J and b = sum J^T r of the factors, in the tangent columns of `cols`.
void accumulate(const std::vector<MarginalFactor>& factors,
                const std::map<const double*, Column>& cols, Eigen::MatrixXd* H,
                Eigen::VectorXd* b) {
  const int n = static_cast<int>(b->size());
  for (const MarginalFactor& f : factors) {
    const int m = f.cost->num_residuals();
    const auto& sizes = f.cost->parameter_block_sizes();
    if (sizes.size() != f.blocks.size())
      throw std::invalid_argument("marginalize: factor block count");
    std::vector<RowMatrix> J_ambient(sizes.size());
    std::vector<double*> J_ptr(sizes.size());
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      J_ambient[i].resize(m, sizes[i]);
      J_ptr[i] = J_ambient[i].data();
    }
    Eigen::VectorXd r(m);
    if (!f.cost->Evaluate(f.blocks.data(), r.data(), J_ptr.data()) || !r.allFinite()) {
      throw std::invalid_argument("marginalize: a factor failed to evaluate");
    }
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const auto it = cols.find(f.blocks[i]);
      if (it == cols.end()) throw std::invalid_argument("marginalize: factor block not listed");
      if (it->second.offset < 0) continue;
      const MarginalBlock& mb = *it->second.block;
      J.middleCols(it->second.offset, mb.tangentSize()) = J_ambient[i] * plusJacobian(mb);
    }
    H->noalias() += J.transpose() * J;
    b->noalias() += J.transpose() * r;
  }
}

/// H* and b* of the header: the dropped columns (after the first n_keep) eliminated, H_mm through
/// its eigen-decomposition (pseudo-inverse).
void schurComplement(const Eigen::MatrixXd& H, const Eigen::VectorXd& b, int n_keep,
                     double relative_eps, Eigen::MatrixXd* H_star, Eigen::VectorXd* b_star) {
  const int n_drop = static_cast<int>(b.size()) - n_keep;
  *H_star = H.topLeftCorner(n_keep, n_keep);
  *b_star = b.head(n_keep);
  if (n_drop == 0) return;
  const Eigen::MatrixXd H_mm =
      0.5 * (H.bottomRightCorner(n_drop, n_drop) + H.bottomRightCorner(n_drop, n_drop).transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H_mm);
  const double eps_m = relative_eps * std::max(es.eigenvalues().maxCoeff(), 0.0);
  const Eigen::VectorXd inv =
      (es.eigenvalues().array() > eps_m).select(es.eigenvalues().cwiseInverse(), 0.0);
  const Eigen::MatrixXd H_mm_inv =
      es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
  const Eigen::MatrixXd H_km = H.topRightCorner(n_keep, n_drop);
  *H_star -= H_km * H_mm_inv * H_km.transpose();
  *b_star -= H_km * H_mm_inv * b.tail(n_drop);
}

}  // namespace

std::optional<MarginalPrior> marginalize(const std::vector<MarginalFactor>& factors,
                                         const std::vector<MarginalizationBlock>& blocks,
                                         double relative_eps) {
  int n_keep = 0;
  int n = 0;
  const auto cols = layColumns(blocks, &n_keep, &n);
  if (n_keep == 0) return std::nullopt;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  accumulate(factors, cols, &H, &b);
  Eigen::MatrixXd H_star;
  Eigen::VectorXd b_star;
  schurComplement(H, b, n_keep, relative_eps, &H_star, &b_star);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H_star + H_star.transpose()));
  const double eps = relative_eps * std::max(es.eigenvalues().maxCoeff(), 0.0);
  std::vector<int> keep_idx;
  for (int i = 0; i < n_keep; ++i) {
    if (es.eigenvalues()(i) > eps && eps > 0.0) keep_idx.push_back(i);
  }
  if (keep_idx.empty()) return std::nullopt;
  MarginalPrior prior;
  const int rank = static_cast<int>(keep_idx.size());
  prior.sqrt_information.resize(rank, n_keep);
  prior.r0.resize(rank);
  for (int k = 0; k < rank; ++k) {
    const double s = std::sqrt(es.eigenvalues()(keep_idx[k]));
    const Eigen::VectorXd v = es.eigenvectors().col(keep_idx[k]);
    prior.sqrt_information.row(k) = s * v.transpose();  // J* = S^1/2 V^T
    prior.r0(k) = v.dot(b_star) / s;                    // r* = S^-1/2 V^T b*
  }
  for (const MarginalizationBlock& mb : blocks) {
    if (mb.constant || mb.drop) continue;
    prior.blocks.push_back(mb.block);
    prior.x0.emplace_back(mb.block.values, mb.block.values + mb.block.size);
  }
  return prior;
}

}  // namespace slammot
