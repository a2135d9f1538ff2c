#include <gtest/gtest.h>

#include <random>

#include "eval/metrics/trajectory_error.hpp"
#include "slammot/core/se3.hpp"

namespace slammot::eval {
namespace {

// A curving drive: 300 poses, 1 m apart, yawing slowly, with some height change.
Trajectory drive() {
  Trajectory t;
  double x = 0, y = 0, yaw = 0;
  for (int i = 0; i < 300; ++i) {
    t.push_back({0.1 * i, poseFromXyzRpy(x, y, 0.01 * std::sin(0.05 * i), 0, 0, yaw)});
    yaw += 0.01;
    x += std::cos(yaw);
    y += std::sin(yaw);
  }
  return t;
}

TEST(TrajectoryError, AgainstItselfIsZero) {
  const Trajectory t = drive();
  const auto r = evaluateTrajectory(t, t);
  EXPECT_NEAR(r.ate.rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(r.ate_aligned.rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(r.rpe_trans_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(r.rpe_rot_rmse_deg, 0.0, 1e-6);
  EXPECT_GT(r.num_segments, 0);
  EXPECT_NEAR(r.kitti_trans_pct, 0.0, 1e-9);
}

// A constant offset of the estimate that does not start at the GT's first pose: against the known
// start the error is that offset; after the SE(3) alignment it is gone, and RPE never sees it.
TEST(TrajectoryError, ConstantOffsetUnalignedAndAligned) {
  const Trajectory gt = drive();
  Trajectory est = gt;
  const Eigen::Vector3d offset(0.3, -0.4, 0.0);  // 0.5 m
  for (auto& p : est) p.T_world_ego.translation() += offset;
  est[0].T_world_ego.translation() -= offset;  // the estimate starts exactly at the known start
  const auto r = evaluateTrajectory(gt, est);
  EXPECT_NEAR(r.ate.max_m, 0.5, 1e-9);
  EXPECT_NEAR(r.ate.mean_m, 0.5 * 299.0 / 300.0, 1e-9);

  Trajectory shifted = gt;
  for (auto& p : shifted) p.T_world_ego.translation() += offset;
  const auto s = evaluateTrajectory(gt, shifted);
  EXPECT_NEAR(s.ate.rmse_m, 0.0, 1e-9);  // known start removes a pure shift
  const Eigen::Isometry3d T = poseFromXyzRpy(0.3, -0.4, 0.0, 0, 0, 0.2);
  Trajectory moved = gt;
  for (auto& p : moved) p.T_world_ego = T * p.T_world_ego;
  moved[0] = gt[0];
  const auto m = evaluateTrajectory(gt, moved);
  EXPECT_GT(m.ate.rmse_m, 1.0);
  EXPECT_NEAR(m.ate_aligned.rmse_m, 0.0, 0.05);  // one pose off, the rest rigidly moved
  Trajectory rigid = gt;
  for (auto& p : rigid) p.T_world_ego = T * p.T_world_ego;
  EXPECT_NEAR(evaluateTrajectory(gt, rigid).ate_aligned.rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(evaluateTrajectory(gt, rigid).rpe_trans_rmse_m, 0.0, 1e-9);
}

// On a straight 1 m/frame drive, an estimate that overstates progress by 1% has a 1% KITTI
// translation error and 1 cm per-frame RPE.
TEST(TrajectoryError, ScaledDriftGivesKittiPercent) {
  Trajectory gt, est;
  for (int i = 0; i < 900; ++i) {
    gt.push_back({0.1 * i, poseFromXyzRpy(i, 0, 0, 0, 0, 0)});
    est.push_back({0.1 * i, poseFromXyzRpy(1.01 * i, 0, 0, 0, 0, 0)});
  }
  const auto r = evaluateTrajectory(gt, est);
  // KITTI ends a segment at the first frame beyond its length (101 m for 100 m) and divides by
  // the nominal length, so each segment reads 1% * (L + 1) / L.
  double expected = 0.0;
  int n = 0;
  for (int first = 0; first < 900; first += 10)
    for (double len : TrajectoryErrorConfig{}.segment_lengths_m)
      if (first + len + 1 < 900) {
        expected += (len + 1.0) / len;
        ++n;
      }
  EXPECT_EQ(r.num_segments, n);
  EXPECT_NEAR(r.kitti_trans_pct, expected / n, 1e-9);
  EXPECT_NEAR(r.kitti_rot_deg_per_100m, 0.0, 1e-9);
  EXPECT_NEAR(r.rpe_trans_mean_m, 0.01, 1e-9);
}

TEST(TrajectoryError, BadInputThrows) {
  const Trajectory gt = drive();
  Trajectory shorter(gt.begin(), gt.end() - 1);
  EXPECT_THROW(evaluateTrajectory(gt, shorter), std::invalid_argument);
  EXPECT_THROW(evaluateTrajectory({}, {}), std::invalid_argument);
  Trajectory nan = gt;
  nan[5].T_world_ego.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(evaluateTrajectory(gt, nan), std::invalid_argument);
}

}  // namespace
}  // namespace slammot::eval
