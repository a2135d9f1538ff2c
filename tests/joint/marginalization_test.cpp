// Marginalisation (marginal_prior_factor.hpp, marginalization.hpp): on a linear-Gaussian chain a
// sliding window that marginalises its oldest state gives the full batch's estimate and
// covariance of the window's states; the prior factor's Jacobians match numeric ones on the
// ego pose manifold; its Minus inverts the manifold's Plus.

#include <array>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <ceres/autodiff_cost_function.h>
#include <ceres/covariance.h>
#include <ceres/gradient_checker.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/marginal_prior_factor.hpp"
#include "slammot/joint/marginalization.hpp"

namespace slammot {
namespace {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

/// r = L (x - mu).
struct LinearPrior {
  Mat2 L;
  Vec2 mu;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    const Eigen::Matrix<T, 2, 1> e(x[0] - T(mu(0)), x[1] - T(mu(1)));
    Eigen::Map<Eigen::Matrix<T, 2, 1>> out(r);
    out = L.cast<T>() * e;
    return true;
  }
};
/// r = L (x1 - A x0 - u).
struct LinearMotion {
  Mat2 L, A;
  Vec2 u;
  template <typename T>
  bool operator()(const T* x0, const T* x1, T* r) const {
    const Eigen::Matrix<T, 2, 1> a(x0[0], x0[1]);
    const Eigen::Matrix<T, 2, 1> b(x1[0], x1[1]);
    Eigen::Map<Eigen::Matrix<T, 2, 1>> out(r);
    out = L.cast<T>() * (b - A.cast<T>() * a - u.cast<T>());
    return true;
  }
};
/// Scalar measurement of the first coordinate: r = (x[0] - z) / sigma.
struct LinearMeasurement {
  double z, sigma;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (x[0] - T(z)) / T(sigma);
    return true;
  }
};

struct Chain {
  std::vector<std::unique_ptr<ceres::CostFunction>> motion, meas;
  std::unique_ptr<ceres::CostFunction> prior;
};

Chain makeChain(int n) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  Chain c;
  Mat2 A;
  A << 1.0, 0.1, 0.0, 1.0;
  Mat2 Lq;
  Lq << 4.0, 0.0, 1.5, 8.0;
  c.prior = std::make_unique<ceres::AutoDiffCostFunction<LinearPrior, 2, 2>>(
      new LinearPrior{2.0 * Mat2::Identity(), Vec2(g(rng), g(rng))});
  for (int i = 0; i < n; ++i) {
    c.meas.push_back(std::make_unique<ceres::AutoDiffCostFunction<LinearMeasurement, 1, 2>>(
        new LinearMeasurement{0.3 * i + 0.2 * g(rng), 0.5 + 0.1 * (i % 3)}));
    if (i + 1 < n) {
      c.motion.push_back(std::make_unique<ceres::AutoDiffCostFunction<LinearMotion, 2, 2, 2>>(
          new LinearMotion{Lq, A, Vec2(0.1 * g(rng), 0.3 + 0.05 * g(rng))}));
    }
  }
  return c;
}

void solveTight(ceres::Problem& p) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.initial_trust_region_radius = 1e16;  // linear problem: Gauss-Newton steps
  o.function_tolerance = o.gradient_tolerance = o.parameter_tolerance = 1e-30;
  o.max_num_iterations = 50;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary s;
  ceres::Solve(o, &p, &s);
}

Mat2 covarianceOf(ceres::Problem& p, const double* a, const double* b) {
  ceres::Covariance::Options o;
  o.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(o);
  std::vector<std::pair<const double*, const double*>> pairs{{a, b}};
  EXPECT_TRUE(cov.Compute(pairs, &p));
  Eigen::Matrix<double, 2, 2, Eigen::RowMajor> C;
  cov.GetCovarianceBlock(a, b, C.data());
  return C;
}

ceres::Problem::Options borrowing() {
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return o;
}

TEST(Marginalization, LinearChainWindowEqualsFullBatch) {
  constexpr int kN = 14;
  constexpr int kW = 4;
  const Chain c = makeChain(kN);
  std::vector<std::array<double, 2>> batch(kN, {0.0, 0.0});
  ceres::Problem full(borrowing());
  full.AddResidualBlock(c.prior.get(), nullptr, batch[0].data());
  for (int i = 0; i < kN; ++i) {
    full.AddResidualBlock(c.meas[i].get(), nullptr, batch[i].data());
    if (i + 1 < kN)
      full.AddResidualBlock(c.motion[i].get(), nullptr, batch[i].data(), batch[i + 1].data());
  }
  solveTight(full);

  std::vector<std::array<double, 2>> win(kN, {0.0, 0.0});
  std::optional<MarginalPrior> prior;  // on the window's oldest state once it is past x_0
  std::unique_ptr<MarginalPriorFactor> prior_factor;
  auto blockOf = [&](int i, bool drop) {
    return MarginalizationBlock{{win[i].data(), MarginalBlockKind::kEuclidean, 2}, drop, false};
  };
  ceres::Problem last(borrowing());
  for (int k = 0; k < kN; ++k) {
    const int first = std::max(0, k - kW + 1);
    ceres::Problem p(borrowing());
    if (first == 0) p.AddResidualBlock(c.prior.get(), nullptr, win[0].data());
    if (prior_factor)
      p.AddResidualBlock(prior_factor.get(), nullptr, prior_factor->parameterBlocks());
    for (int i = first; i <= k; ++i) {
      p.AddResidualBlock(c.meas[i].get(), nullptr, win[i].data());
      if (i < k) p.AddResidualBlock(c.motion[i].get(), nullptr, win[i].data(), win[i + 1].data());
    }
    solveTight(p);
    if (k == kN - 1) break;
    if (k - first + 1 == kW) {  // the oldest leaves: fold its factors into a prior on the next
      std::vector<MarginalFactor> f{
          {c.meas[first].get(), {win[first].data()}},
          {c.motion[first].get(), {win[first].data(), win[first + 1].data()}}};
      if (first == 0) f.push_back({c.prior.get(), {win[0].data()}});
      if (prior_factor) f.push_back({prior_factor.get(), prior_factor->parameterBlocks()});
      prior = marginalize(f, {blockOf(first, true), blockOf(first + 1, false)});
      ASSERT_TRUE(prior.has_value());
      EXPECT_EQ(prior->rank(), 2);
      prior_factor = std::make_unique<MarginalPriorFactor>(*prior);
    }
    if (k + 1 < kN) win[k + 1] = {win[k][0] + 1.0, win[k][1] - 0.5};  // a poor initial guess
  }
  // Rebuild the final window problem for its covariance (same factors, solved values).
  const int first = kN - kW;
  last.AddResidualBlock(prior_factor.get(), nullptr, prior_factor->parameterBlocks());
  for (int i = first; i < kN; ++i) {
    last.AddResidualBlock(c.meas[i].get(), nullptr, win[i].data());
    if (i + 1 < kN)
      last.AddResidualBlock(c.motion[i].get(), nullptr, win[i].data(), win[i + 1].data());
  }
  for (int i = first; i < kN; ++i) {
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(win[i][d], batch[i][d], 1e-9) << "state " << i;
    for (int j = i; j < kN; ++j) {
      const Mat2 Cw = covarianceOf(last, win[i].data(), win[j].data());
      const Mat2 Cb = covarianceOf(full, batch[i].data(), batch[j].data());
      EXPECT_LT((Cw - Cb).cwiseAbs().maxCoeff(), 1e-9) << i << "," << j << "\n" << Cw << "\n" << Cb;
    }
  }
  // Not trivially equal: the window's oldest state is uncertain (a held state would be exact).
  EXPECT_GT(covarianceOf(last, win[first].data(), win[first].data()).trace(), 1e-3);
}

TEST(MarginalPriorFactor, MinusInvertsTheEgoManifoldPlus) {
  const auto m = makeEgoPoseManifold();
  const EgoPoseBlock x0 = toEgoPoseBlock(poseFromXyzRpy(1.0, -2.0, 0.3, 0.1, -0.05, 2.0));
  const MarginalBlock b{nullptr, MarginalBlockKind::kEgoPose, kEgoPoseSize};
  Vector6d d;
  d << 0.3, -0.1, 0.2, 0.4, -0.2, 0.6;  // a large rotation: exact, not only first order
  EgoPoseBlock y{};
  ASSERT_TRUE(m->Plus(x0.data(), d.data(), y.data()));
  Vector6d back;
  marginalBlockMinus(b, y.data(), x0.data(), back.data());
  EXPECT_LT((back - d).norm(), 1e-12);
}

TEST(MarginalPriorFactor, GradientMatchesNumericOnTheManifold) {
  EgoPoseBlock a = toEgoPoseBlock(poseFromXyzRpy(2.0, 1.0, 0.1, 0.03, -0.02, 0.2));
  EgoPoseBlock b = toEgoPoseBlock(poseFromXyzRpy(3.1, 1.2, 0.0, -0.01, 0.04, 0.6));
  std::array<double, 3> e{0.5, -1.0, 2.0};
  MarginalPrior prior;
  prior.blocks = {{a.data(), MarginalBlockKind::kEgoPose, 7},
                  {e.data(), MarginalBlockKind::kEuclidean, 3},
                  {b.data(), MarginalBlockKind::kEgoPose, 7}};
  for (const MarginalBlock& mb : prior.blocks)
    prior.x0.emplace_back(mb.values, mb.values + mb.size);
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  prior.sqrt_information = Eigen::MatrixXd::NullaryExpr(10, 15, [&]() { return g(rng); });
  prior.r0 = Eigen::VectorXd::NullaryExpr(10, [&]() { return g(rng); });
  std::unique_ptr<ceres::CostFunction> f(MarginalPriorFactor::Create(prior));
  const auto m1 = makeEgoPoseManifold();
  const auto m3 = makeEgoPoseManifold();
  const std::vector<const ceres::Manifold*> manifolds{m1.get(), nullptr, m3.get()};
  ceres::NumericDiffOptions opts;
  ceres::GradientChecker checker(f.get(), &manifolds, opts);
  // At the linearisation point and away from it (large rotation, opposite quaternion sign).
  for (double yaw_off : {0.0, 0.3, 2.5}) {
    EgoPoseBlock bb = toEgoPoseBlock(poseFromXyzRpy(3.3, 1.0, 0.1, 0.02, 0.04, 0.6 + yaw_off));
    if (yaw_off > 1.0) {
      for (int i = 3; i < 7; ++i) bb[i] = -bb[i];
    }
    std::array<double, 3> ee{0.7, -1.1, 2.2};
    const bool at_x0 = yaw_off == 0.0;
    const double* params[] = {a.data(), at_x0 ? e.data() : ee.data(), at_x0 ? b.data() : bb.data()};
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << yaw_off << "\n" << results.error_log;
  }
  // At x0 the residual is r0.
  const double* at_x0[] = {a.data(), e.data(), b.data()};
  Eigen::VectorXd r(10);
  ASSERT_TRUE(f->Evaluate(at_x0, r.data(), nullptr));
  EXPECT_LT((r - prior.r0).norm(), 1e-12);
}

}  // namespace
}  // namespace slammot
