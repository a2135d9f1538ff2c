// Gradient checks of the CTRV motion factor (Eq. 11) and the constant-velocity factor (Eq. 12).

#include <memory>

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "slammot/factors/constant_velocity_factor.hpp"
#include "slammot/factors/ctrv_motion_factor.hpp"

namespace slammot {
namespace {

TEST(CtrvMotionFactor, ResidualIsPredictionMinusState) {
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  std::unique_ptr<ceres::CostFunction> f(CtrvMotionFactor::Create(0.1, I));
  double prev[4] = {1.0, 2.0, 0.5, 0.3};
  double vel[2] = {10.0, 0.0};
  double curr[4] = {1.0 + std::cos(0.3), 2.0 + std::sin(0.3), 0.5, 0.3 + 2.0 * M_PI};
  const double* params[] = {prev, vel, curr};
  double r[4];
  ASSERT_TRUE(f->Evaluate(params, r, nullptr));
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-12);  // yaw row wrapped
  curr[0] += 0.5;
  ASSERT_TRUE(f->Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], -0.5, 1e-12);
}

TEST(CtrvMotionFactor, GradientMatchesNumericIncludingZeroTurnRate) {
  Eigen::Matrix4d sqrt_info = Eigen::Vector4d(3.0, 2.5, 4.0, 7.0).asDiagonal();
  sqrt_info(0, 1) = 0.4;
  std::unique_ptr<ceres::CostFunction> f(CtrvMotionFactor::Create(0.1, sqrt_info));
  ceres::NumericDiffOptions opts;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(f.get(), no_manifolds, opts);
  for (double omega : {0.0, 1e-6, 0.4, -1.2}) {
    double prev[4] = {1.0, -2.0, 0.4, 0.7};
    double vel[2] = {8.0, omega};
    double curr[4] = {1.6, -1.3, 0.45, 0.75};
    const double* params[] = {prev, vel, curr};
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << omega << "\n" << results.error_log;
  }
}

TEST(CtrvMotionFactor, ConstantVelocityReadingMovesAlongVxVyWhateverTheHeading) {
  std::unique_ptr<ceres::CostFunction> f(
      CtrvMotionFactor::Create(0.1, Eigen::Matrix4d::Identity(), /*constant_velocity=*/true));
  double prev[4] = {1.0, 2.0, 0.5, 0.3};
  double vel[2] = {-3.0, 8.0};  // sideways and backwards relative to the heading 0.3
  double curr[4] = {0.7, 2.8, 0.5, 0.3};
  const double* params[] = {prev, vel, curr};
  double r[4];
  ASSERT_TRUE(f->Evaluate(params, r, nullptr));
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-12);
  ceres::NumericDiffOptions opts;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(f.get(), no_manifolds, opts);
  curr[0] += 0.2;
  curr[3] += 0.1;
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << results.error_log;
}

TEST(ConstantVelocityFactor, ResidualAndGradient) {
  const Eigen::Matrix2d sqrt_info = Eigen::Vector2d(2.0, 5.0).asDiagonal();
  std::unique_ptr<ceres::CostFunction> f(ConstantVelocityFactor::Create(sqrt_info));
  double a[2] = {10.0, 0.1};
  double b[2] = {9.5, 0.3};
  const double* params[] = {a, b};
  double r[2];
  ASSERT_TRUE(f->Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  EXPECT_NEAR(r[1], -1.0, 1e-12);
  ceres::NumericDiffOptions opts;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(f.get(), no_manifolds, opts);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(params, 1e-8, &results)) << results.error_log;
}

}  // namespace
}  // namespace slammot
