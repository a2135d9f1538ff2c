// Max-mixture perception factor (Eq. 2-7, 10): nearest component, switching, normalisation row,
// gate as null component, gradient against numeric differentiation on the ego manifold.

#include <memory>

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/factors/max_mixture_perception_factor.hpp"

namespace slammot {
namespace {

Box3 boxAt(double x, double y, double yaw) {
  Box3 b;
  b.center_m = {x, y, 0.5};
  b.length_m = 4.0;
  b.width_m = 1.8;
  b.height_m = 1.5;
  b.yaw_rad = yaw;
  return b;
}

std::vector<PerceptionComponent> threeComponents(const Eigen::Matrix4d& Sigma) {
  return {makePerceptionComponent(0, boxAt(0.0, 0.0, 0.0), Sigma, 1.0),
          makePerceptionComponent(1, boxAt(5.0, 0.0, 0.1), Sigma, 1.0),
          makePerceptionComponent(2, boxAt(10.0, 1.0, -0.1), Sigma, 1.0)};
}

Eigen::Matrix4d sigmaDiag(double pos, double yaw) {
  return Eigen::Vector4d(pos * pos, pos * pos, pos * pos, yaw * yaw).asDiagonal();
}

TEST(MaxMixtureFactor, PicksTheNearestComponentAndSwitchesWhenTheStateMoves) {
  MaxMixturePerceptionFactor f(threeComponents(sigmaDiag(1.0, 0.5)), 1.0, 1e9);
  const EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  double pose[4] = {4.6, 0.2, 0.5, 0.05};
  EXPECT_EQ(f.select(pose, ego.data()).component, 1);
  pose[0] = 1.0;
  EXPECT_EQ(f.select(pose, ego.data()).component, 0);
  pose[0] = 8.2;
  pose[1] = 0.9;
  EXPECT_EQ(f.select(pose, ego.data()).component, 2);
  // Residual = whitened error of the selected component, normalisation row 0 (equal weights).
  const double* params[] = {pose, ego.data()};
  double r[5];
  ASSERT_TRUE(f.Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], 8.2 - 10.0, 1e-12);
  EXPECT_NEAR(r[2], 0.9 - 1.0, 1e-12);
  EXPECT_NEAR(r[4], (0.05 + 0.1) / 0.5, 1e-12);
}

TEST(MaxMixtureFactor, ComponentsAreTakenThroughTheEgoPose) {
  // Detection 10 m ahead of an ego at (100, 50) facing +y: in the world it is at (100, 60).
  const Eigen::Isometry3d T_world_ego = poseFromXyzRpy(100.0, 50.0, 0.0, 0.0, 0.0, M_PI / 2.0);
  const EgoPoseBlock ego = toEgoPoseBlock(T_world_ego);
  std::vector<PerceptionComponent> c{
      makePerceptionComponent(7, boxAt(10.0, 0.0, 0.0), sigmaDiag(0.5, 0.2), 1.0)};
  MaxMixturePerceptionFactor f(std::move(c), 1.0, 6.5);
  double pose[4] = {100.0, 60.0, 0.5, M_PI / 2.0};
  const auto s = f.select(pose, ego.data());
  EXPECT_EQ(s.component, 0);
  EXPECT_NEAR(s.mahalanobis_sq, 0.0, 1e-18);
}

TEST(MaxMixtureFactor, NormalisationRowFavoursConfidentNarrowComponents) {
  const Eigen::Matrix4d S = sigmaDiag(1.0, 0.5);
  std::vector<PerceptionComponent> c{makePerceptionComponent(0, boxAt(0, 0, 0), S, 0.9),
                                     makePerceptionComponent(1, boxAt(0, 0, 0), S, 0.3)};
  MaxMixturePerceptionFactor f(std::move(c), 1.0, 1e9);
  const EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  double pose[4] = {0.1, 0.0, 0.5, 0.0};
  EXPECT_EQ(f.select(pose, ego.data()).component, 0);
  // Component 1's row: sqrt(-2 ln(c_1 / c_max)) = sqrt(2 ln 3); it wins only when much closer.
  std::vector<PerceptionComponent> c2{makePerceptionComponent(0, boxAt(0, 0, 0), S, 0.9),
                                      makePerceptionComponent(1, boxAt(3, 0, 0), S, 0.3)};
  MaxMixturePerceptionFactor g(std::move(c2), 1.0, 1e9);
  double near1[4] = {1.8, 0.0, 0.5, 0.0};  // d0^2 = 3.24, d1^2 + 2 ln 3 = 1.44 + 2.20 = 3.64
  EXPECT_EQ(g.select(near1, ego.data()).component, 0);
  double nearer1[4] = {2.0, 0.0, 0.5, 0.0};  // 4.0 vs 1.0 + 2.20
  EXPECT_EQ(g.select(nearer1, ego.data()).component, 1);
  const double* params[] = {nearer1, ego.data()};
  double r[5];
  ASSERT_TRUE(g.Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], std::sqrt(2.0 * std::log(3.0)), 1e-12);
}

TEST(MaxMixtureFactor, GateIsTheNullComponentAndLowPredictionConfidenceWidensIt) {
  const EgoPoseBlock ego = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  std::vector<PerceptionComponent> c{
      makePerceptionComponent(0, boxAt(0, 0, 0), sigmaDiag(1.0, 0.5), 1.0)};
  double pose[4] = {2.8, 0.0, 0.5, 0.0};  // ||.||^2 = 7.84
  MaxMixturePerceptionFactor sure(c, 1.0, 6.5);
  EXPECT_EQ(sure.select(pose, ego.data()).component, -1);  // 7.84 > 6.5
  MaxMixturePerceptionFactor unsure(c, 0.7, 6.5);
  const auto s = unsure.select(pose, ego.data());
  EXPECT_EQ(s.component, 0);  // 0.7 * 7.84 = 5.49 < 6.5
  EXPECT_NEAR(s.gated_cost, 0.7 * 7.84, 1e-9);
  // Outside the gate: constant residual, zero Jacobian.
  const double* params[] = {pose, ego.data()};
  double r[5];
  double j0[20];
  double j1[35];
  double* jac[] = {j0, j1};
  ASSERT_TRUE(sure.Evaluate(params, r, jac));
  EXPECT_NEAR(r[0], std::sqrt(6.5), 1e-12);
  for (double v : j0) EXPECT_EQ(v, 0.0);
  for (double v : j1) EXPECT_EQ(v, 0.0);
}

TEST(MaxMixtureFactor, GradientMatchesNumericOnTheEgoManifold) {
  Eigen::Matrix4d S = sigmaDiag(0.7, 0.3);
  S(0, 1) = S(1, 0) = 0.2;
  std::vector<PerceptionComponent> c{
      makePerceptionComponent(0, boxAt(12.0, -3.0, 0.4), S, 0.8),
      makePerceptionComponent(1, boxAt(20.0, 4.0, -1.0), S * 2.0, 0.6),
      makePerceptionComponent(2, boxAt(-6.0, 8.0, 2.5), S, 0.9)};
  MaxMixturePerceptionFactor f(std::move(c), 0.8, 6.5);
  const Eigen::Isometry3d T = poseFromXyzRpy(30.0, -12.0, 1.2, 0.03, -0.02, 0.9);
  EgoPoseBlock ego = toEgoPoseBlock(T);
  EgoPoseManifold manifold;
  std::vector<const ceres::Manifold*> manifolds{nullptr, &manifold};
  // Ridders' first step is 1% of the parameter (0.4 m at x = 40 m): it would cross the gate, where
  // both sides read the constant null component. Start it small instead.
  ceres::NumericDiffOptions opts;
  opts.ridders_relative_initial_step_size = 1e-4;
  ceres::GradientChecker checker(&f, &manifolds, opts);
  int checked = 0;
  for (int j = 0; j < 3; ++j) {
    const PerceptionComponent& comp = f.components()[j];
    const Eigen::Vector3d p = T * comp.center_ego_m + Eigen::Vector3d(0.3, -0.2, 0.1);
    double pose[4] = {p.x(), p.y(), p.z(), comp.yaw_ego_rad + 0.9 + 0.1};
    ASSERT_EQ(f.select(pose, ego.data()).component, j);
    const double* params[] = {pose, ego.data()};
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << j << "\n" << results.error_log;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST(MaxMixtureFactor, SolveConvergesToTheComponentTheStateStartsNear) {
  const EgoPoseBlock ego_init = toEgoPoseBlock(Eigen::Isometry3d::Identity());
  for (double start_x : {1.2, 4.1, 8.7}) {
    EgoPoseBlock ego = ego_init;
    double pose[4] = {start_x, 0.3, 0.2, 0.0};
    ceres::Problem problem;
    problem.AddParameterBlock(ego.data(), kEgoPoseSize);
    problem.SetParameterBlockConstant(ego.data());
    problem.AddResidualBlock(
        MaxMixturePerceptionFactor::Create(threeComponents(sigmaDiag(0.5, 0.3)), 1.0, 1e9), nullptr,
        pose, ego.data());
    ceres::Solver::Options o;
    o.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem, &summary);
    const double expect_x = start_x < 2.5 ? 0.0 : (start_x < 7.5 ? 5.0 : 10.0);
    EXPECT_NEAR(pose[0], expect_x, 1e-6) << start_x;
  }
}

}  // namespace
}  // namespace slammot
