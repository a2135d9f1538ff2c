#pragma once
// Gaussian prior left behind when states leave the fixed-lag window (marginalisation, as in the
// sliding-window estimators OKVIS and VINS-Mono; Ceres has none built in).
//
// Derivation. Let x = (x_k, x_m): kept blocks x_k, blocks to drop x_m, and F the factors that
// touch x_m (the Markov blanket). Linearised at the current estimate x0 on the manifold,
// x = x0 [+] dx, each factor i gives r_i(x) ~ r_i + J_i dx, with J_i the tangent Jacobian
// (ambient Jacobian times the manifold's PlusJacobian). Their cost
//   1/2 sum_i |r_i + J_i dx|^2 = 1/2 dx^T H dx + b^T dx + c,   H = sum J_i^T J_i,  b = sum J_i^T
//   r_i
// is minimised over dx_m in closed form (Schur complement):
//   H* = H_kk - H_km H_mm^-1 H_mk,   b* = b_k - H_km H_mm^-1 b_m
// leaving 1/2 dx_k^T H* dx_k + b*^T dx_k: exactly what F said about x_k (for linear-Gaussian
// factors, the marginal of the batch posterior). Factored as H* = V S V^T (eigenvalues below a
// relative epsilon dropped: directions F did not constrain carry no information),
//   J* = S^1/2 V^T,   r* = S^-1/2 V^T b*,   so 1/2 |r* + J* dx_k|^2 = the same up to a constant.
// The factor is that residual at any later estimate, with dx_k measured from the stored
// linearisation point:
//   r(x_k) = r* + J* (x_k [-] x0_k)
// [-] is the manifold's Minus: Euclidean y - x; the ego pose block (t, q) of ego_pose_block.hpp:
// (t - t0, log(q q0^-1)) with Ceres' EigenQuaternionManifold convention (Plus(q, d) = exp(d) q,
// |d| half the rotation angle), so Minus(Plus(x0, d), x0) = d and the Jacobian at x0 is exactly
// the J* of the Schur step.
//
// Consistency (first-estimate Jacobians): J* is frozen at x0 while the factors still in the window
// are relinearised. The classic failure (VINS, EKF-SLAM) is spurious information along directions
// that are unobservable, e.g. the global pose: a stale prior can claim knowledge of them. Here the
// gauge prior (Eq. 13) makes every direction of the ego chain observable and is itself
// marginalised into the prior, so H* has no null space to corrupt. The guard is the rank test
// above (H* is never inverted; unconstrained directions are dropped, not invented) plus the
// residual's exact manifold Minus, which keeps the prior a Gaussian about x0 [+] (-J*^+ r*)
// however far the estimate moves; the NEES check (results.json) measures the outcome.
//
// Parameter blocks: the kept blocks in stored order (each Euclidean of its size, or an ego pose
// block, 7). Residual: rank of H*.

#include <memory>
#include <vector>

#include <ceres/cost_function.h>
#include <Eigen/Core>

namespace slammot {

enum class MarginalBlockKind { kEuclidean, kEgoPose };

/// One parameter block of a marginal prior (or of the marginalisation it comes from).
struct MarginalBlock {
  double* values = nullptr;  ///< Not owned.
  MarginalBlockKind kind = MarginalBlockKind::kEuclidean;
  int size = 0;  ///< Ambient size (7 for an ego pose).
  int tangentSize() const { return kind == MarginalBlockKind::kEgoPose ? 6 : size; }
};

/// The stored linearisation: blocks, their values x0 at marginalisation, J* and r*.
struct MarginalPrior {
  std::vector<MarginalBlock> blocks;
  std::vector<std::vector<double>> x0;  ///< Per block, its ambient values at marginalisation.
  Eigen::MatrixXd sqrt_information;     ///< J*: rank x sum of tangent sizes.
  Eigen::VectorXd r0;                   ///< r*: rank.
  int rank() const { return static_cast<int>(r0.size()); }
  int tangentSize() const;
};

/// Tangent difference y [-] x of one block (the header's Minus), written to `out`.
template <typename T>
void marginalBlockMinus(const MarginalBlock& b, const T* y, const double* x, T* out);

class MarginalPriorFactor : public ceres::CostFunction {
 public:
  explicit MarginalPriorFactor(MarginalPrior prior);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
  /// Parameter blocks in the order the factor expects them.
  std::vector<double*> parameterBlocks() const;
  const MarginalPrior& prior() const { return prior_; }

  static MarginalPriorFactor* Create(const MarginalPrior& prior) {
    return new MarginalPriorFactor(prior);
  }

 private:
  MarginalPrior prior_;
};

}  // namespace slammot
