#include "slammot/factors/marginal_prior_factor.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <ceres/jet.h>

namespace slammot {
namespace {

using ceres::atan2;
using ceres::sqrt;
using std::atan2;
using std::sqrt;

/// log(q q0^-1) in Ceres' EigenQuaternionManifold tangent (xyzw storage).
template <typename T>
void quaternionMinus(const T* q, const double* q0, T* out) {
  // z = q * conj(q0), Hamilton product with (x, y, z, w) storage.
  const T w0(q0[3]);
  const T x0(-q0[0]), y0(-q0[1]), z0(-q0[2]);
  T z[4];
  z[0] = q[3] * x0 + q[0] * w0 + q[1] * z0 - q[2] * y0;
  z[1] = q[3] * y0 - q[0] * z0 + q[1] * w0 + q[2] * x0;
  z[2] = q[3] * z0 + q[0] * y0 - q[1] * x0 + q[2] * w0;
  z[3] = q[3] * w0 - q[0] * x0 - q[1] * y0 - q[2] * z0;
  if (z[3] < T(0.0)) {  // same rotation, the short way round
    for (T& c : z) c = -c;
  }
  const T n2 = z[0] * z[0] + z[1] * z[1] + z[2] * z[2];
  T scale;
  if (n2 < T(1e-16)) {
    // atan2(n, w) / n = (1/w) (1 - n^2 / (3 w^2) + ...): no sqrt at n = 0 (Jets stay finite).
    scale = (T(1.0) - n2 / (T(3.0) * z[3] * z[3])) / z[3];
  } else {
    const T n = sqrt(n2);
    scale = atan2(n, z[3]) / n;
  }
  for (int i = 0; i < 3; ++i) out[i] = scale * z[i];
}

}  // namespace

int MarginalPrior::tangentSize() const {
  int n = 0;
  for (const MarginalBlock& b : blocks) n += b.tangentSize();
  return n;
}

template <typename T>
void marginalBlockMinus(const MarginalBlock& b, const T* y, const double* x, T* out) {
  if (b.kind == MarginalBlockKind::kEuclidean) {
    for (int i = 0; i < b.size; ++i) out[i] = y[i] - T(x[i]);
    return;
  }
  for (int i = 0; i < 3; ++i) out[i] = y[i] - T(x[i]);
  quaternionMinus(y + 3, x + 3, out + 3);
}

template void marginalBlockMinus<double>(const MarginalBlock&, const double*, const double*,
                                         double*);
template void marginalBlockMinus<ceres::Jet<double, 4>>(const MarginalBlock&,
                                                        const ceres::Jet<double, 4>*, const double*,
                                                        ceres::Jet<double, 4>*);

MarginalPriorFactor::MarginalPriorFactor(MarginalPrior prior) : prior_(std::move(prior)) {
  if (prior_.x0.size() != prior_.blocks.size() || prior_.sqrt_information.rows() != prior_.rank() ||
      prior_.sqrt_information.cols() != prior_.tangentSize()) {
    throw std::invalid_argument("MarginalPriorFactor: inconsistent prior dimensions");
  }
  set_num_residuals(prior_.rank());
  for (const MarginalBlock& b : prior_.blocks) mutable_parameter_block_sizes()->push_back(b.size);
}

std::vector<double*> MarginalPriorFactor::parameterBlocks() const {
  std::vector<double*> out;
  for (const MarginalBlock& b : prior_.blocks) out.push_back(b.values);
  return out;
}

bool MarginalPriorFactor::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  using Jet = ceres::Jet<double, 4>;
  const int n = prior_.tangentSize();
  Eigen::VectorXd dx(n);
  // Per block, d(dx_block)/d(ambient): identity for Euclidean parts, a Jet for the quaternion.
  std::vector<Eigen::MatrixXd> d_minus(prior_.blocks.size());
  int offset = 0;
  for (std::size_t i = 0; i < prior_.blocks.size(); ++i) {
    const MarginalBlock& b = prior_.blocks[i];
    marginalBlockMinus(b, parameters[i], prior_.x0[i].data(), dx.data() + offset);
    if (jacobians != nullptr && jacobians[i] != nullptr) {
      Eigen::MatrixXd D = Eigen::MatrixXd::Zero(b.tangentSize(), b.size);
      if (b.kind == MarginalBlockKind::kEuclidean) {
        D.setIdentity();
      } else {
        D.topLeftCorner<3, 3>().setIdentity();
        Jet q[4];
        for (int k = 0; k < 4; ++k) q[k] = Jet(parameters[i][3 + k], k);
        Jet out[3];
        quaternionMinus(q, prior_.x0[i].data() + 3, out);
        for (int r = 0; r < 3; ++r) D.block<1, 4>(3 + r, 3) = out[r].v.transpose();
      }
      d_minus[i] = std::move(D);
    }
    offset += b.tangentSize();
  }
  Eigen::Map<Eigen::VectorXd>(residuals, prior_.rank()) = prior_.r0 + prior_.sqrt_information * dx;
  if (jacobians == nullptr) return true;
  offset = 0;
  for (std::size_t i = 0; i < prior_.blocks.size(); ++i) {
    const MarginalBlock& b = prior_.blocks[i];
    if (jacobians[i] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[i], prior_.rank(), b.size) =
          prior_.sqrt_information.middleCols(offset, b.tangentSize()) * d_minus[i];
    }
    offset += b.tangentSize();
  }
  return true;
}

}  // namespace slammot
