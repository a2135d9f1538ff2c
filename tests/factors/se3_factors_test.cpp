// The joint graph's own factors: odometry (Eq. 9) and the gauge prior (Eq. 13), residual values
// and analytic (autodiff) Jacobians against numeric ones on the pose manifold.

#include <memory>

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/ego_pose_prior_factor.hpp"
#include "slammot/factors/odometry_factor.hpp"
#include "slammot/factors/pose_error.hpp"
#include "slammot/odometry/odometry_result.hpp"

namespace slammot {
namespace {

Vector6d residual(const ceres::CostFunction& f, const double* a, const double* b = nullptr) {
  const double* params[] = {a, b};
  Vector6d r;
  EXPECT_TRUE(f.Evaluate(params, r.data(), nullptr));
  return r;
}

TEST(OdometryFactor, ZeroAtTheMeasurementAndPerturbationOtherwise) {
  const Eigen::Isometry3d T_a = poseFromXyzRpy(3.0, -1.0, 0.2, 0.02, -0.01, 0.7);
  const Eigen::Isometry3d T_ab = poseFromXyzRpy(1.2, 0.1, 0.0, 0.0, 0.01, 0.05);
  std::unique_ptr<ceres::CostFunction> f(OdometryFactor::Create(T_ab, Matrix6d::Identity()));
  EgoPoseBlock a = toEgoPoseBlock(T_a);
  EgoPoseBlock b = toEgoPoseBlock(T_a * T_ab);
  EXPECT_LT(residual(*f, a.data(), b.data()).norm(), 1e-12);
  // A small right perturbation of the later pose comes back as the residual (first order).
  Vector6d delta;
  delta << 0.01, -0.02, 0.005, 0.002, -0.001, 0.003;
  b = toEgoPoseBlock(T_a * T_ab * expSE3(delta));
  EXPECT_LT((residual(*f, a.data(), b.data()) - delta).norm(), 1e-4);
  // Whitening: sqrt information scales the residual.
  std::unique_ptr<ceres::CostFunction> g(OdometryFactor::Create(T_ab, 10.0 * Matrix6d::Identity()));
  EXPECT_LT((residual(*g, a.data(), b.data()) - 10.0 * delta).norm(), 1e-3);
}

TEST(OdometryFactor, GradientMatchesNumericOnTheManifold) {
  Matrix6d sqrt_info = Matrix6d::Identity() * 5.0;
  sqrt_info(0, 3) = 0.7;
  sqrt_info(4, 1) = -1.3;
  const Eigen::Isometry3d T_ab = poseFromXyzRpy(1.0, 0.3, -0.1, 0.05, 0.02, 0.4);
  std::unique_ptr<ceres::CostFunction> f(OdometryFactor::Create(T_ab, sqrt_info));
  const auto m1 = makeEgoPoseManifold();
  const auto m2 = makeEgoPoseManifold();
  const std::vector<const ceres::Manifold*> manifolds{m1.get(), m2.get()};
  ceres::NumericDiffOptions opts;
  ceres::GradientChecker checker(f.get(), &manifolds, opts);
  // Near the measurement and far from it (large rotation error, opposite quaternion sign).
  for (double yaw_off : {0.0, 0.3, 2.5}) {
    EgoPoseBlock a = toEgoPoseBlock(poseFromXyzRpy(2.0, 1.0, 0.1, 0.03, -0.02, 0.2));
    EgoPoseBlock b = toEgoPoseBlock(poseFromXyzRpy(3.1, 1.2, 0.0, -0.01, 0.04, 0.6 + yaw_off));
    for (int i = 3; i < 7; ++i) b[i] = -b[i];  // q and -q are the same rotation
    const double* params[] = {a.data(), b.data()};
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << yaw_off << "\n" << results.error_log;
  }
}

TEST(EgoPosePriorFactor, ResidualAndGradient) {
  const Eigen::Isometry3d T0 = poseFromXyzRpy(1.0, 2.0, 0.5, 0.0, 0.0, 1.0);
  std::unique_ptr<ceres::CostFunction> f(EgoPosePriorFactor::Create(T0, 0.1, 0.01));
  EgoPoseBlock x = toEgoPoseBlock(T0);
  EXPECT_LT(residual(*f, x.data()).norm(), 1e-12);
  Vector6d delta;
  delta << 0.01, 0.0, 0.0, 0.0, 0.0, 0.001;
  x = toEgoPoseBlock(T0 * expSE3(delta));
  const Vector6d r = residual(*f, x.data());
  EXPECT_NEAR(r(0), 0.1, 1e-6);  // 0.01 m / 0.1 m
  EXPECT_NEAR(r(5), 0.1, 1e-6);  // 0.001 rad / 0.01 rad
  const auto m = makeEgoPoseManifold();
  const std::vector<const ceres::Manifold*> manifolds{m.get()};
  ceres::NumericDiffOptions opts;
  ceres::GradientChecker checker(f.get(), &manifolds, opts);
  x = toEgoPoseBlock(poseFromXyzRpy(1.5, 1.0, 0.4, 0.1, -0.2, 0.3));
  const double* params[] = {x.data()};
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << results.error_log;
}

TEST(PoseSqrtInformation, WhitensFloorsAndFallsBack) {
  Matrix6d cov = Matrix6d::Zero();
  cov.diagonal() << 0.04, 0.01, 0.01, 1e-4, 1e-4, 4e-4;
  cov(0, 1) = cov(1, 0) = 0.005;
  const Matrix6d S = poseSqrtInformation(cov, 1e-9, 1e-9, 1.0, 1.0);
  EXPECT_LT((S.transpose() * S - cov.inverse()).norm() / cov.inverse().norm(), 1e-6);
  // A zero covariance (e.g. keyframe 0) is floored, a NaN one replaced by the fallback.
  const Matrix6d Z = poseSqrtInformation(Matrix6d::Zero(), 0.01, 0.001, 1.0, 1.0);
  EXPECT_NEAR(Z(0, 0), 100.0, 1e-9);
  EXPECT_NEAR(Z(5, 5), 1000.0, 1e-6);
  const Matrix6d N = poseSqrtInformation(Matrix6d::Constant(std::nan("")), 0.01, 0.001, 0.5, 0.05);
  EXPECT_NEAR(N(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(N(3, 3), 20.0, 1e-12);
}

}  // namespace
}  // namespace slammot
