// The ego keyframe window: anchoring of keyframes and non-keyframes, chaining from the corrected
// estimate, the fixed lag, and the gauge prior.

#include <cmath>
#include <stdexcept>

#include <ceres/problem.h>
#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "slammot/core/se3.hpp"
#include "slammot/joint/ego_keyframe_window.hpp"

namespace slammot {
namespace {

OdometryResult keyframe(int index, const Eigen::Isometry3d& T_world,
                        const Eigen::Isometry3d& T_rel) {
  OdometryResult o;
  o.T_world_ego = T_world;
  o.converged = true;
  o.is_keyframe = true;
  o.keyframe_index = index;
  o.T_prevkf_kf = T_rel;
  o.covariance_prevkf_kf = Matrix6d::Identity() * 1e-4;
  return o;
}

Eigen::Isometry3d xy(double x, double y) { return poseFromXyzRpy(x, y, 0.0, 0.0, 0.0, 0.0); }

TEST(EgoKeyframeWindow, NonKeyframesAnchorToTheLatestKeyframe) {
  EgoKeyframeWindow w(JointConfig{}, 3);
  const EgoAnchor a0 = w.addOdometry(keyframe(0, xy(0, 0), xy(0, 0)), 0, xy(0, 0));
  EXPECT_TRUE(a0.new_keyframe);
  OdometryResult o;
  o.T_world_ego = xy(0.4, 0.0);
  o.keyframe_index = 0;
  o.T_kf_ego = xy(0.5, 0.1);  // the relative odometry wins over the absolute pose
  const EgoAnchor a1 = w.addOdometry(o, 1, xy(0, 0));
  EXPECT_FALSE(a1.new_keyframe);
  EXPECT_EQ(a1.block, a0.block);
  EXPECT_LT((a1.T_kf_ego.translation() - Eigen::Vector3d(0.5, 0.1, 0.0)).norm(), 1e-12);
}

TEST(EgoKeyframeWindow, NewKeyframesStartFromTheCorrectedEstimate) {
  EgoKeyframeWindow w(JointConfig{}, 2);
  const EgoAnchor a0 = w.addOdometry(keyframe(0, xy(0, 0), xy(0, 0)), 0, xy(0, 0));
  // Pretend a solve corrected keyframe 0 by +0.3 m in y.
  const EgoPoseBlock corrected = toEgoPoseBlock(xy(0.0, 0.3));
  std::copy(corrected.begin(), corrected.end(), a0.block);
  const EgoAnchor a1 = w.addOdometry(keyframe(1, xy(1.0, 0.0), xy(1.0, 0.0)), 1, xy(0, 0));
  EXPECT_LT((fromEgoPoseBlock(a1.block).translation() - Eigen::Vector3d(1.0, 0.3, 0.0)).norm(),
            1e-12);
  EXPECT_TRUE(w.keyframes().front().has_prior);
  EXPECT_TRUE(w.keyframes().back().has_odometry);
}

TEST(EgoKeyframeWindow, FixedLagHoldsTheOldestAndStaysBounded) {
  JointConfig c;
  c.window_keyframes = 4;
  EgoKeyframeWindow w(c, 2);
  for (int k = 0; k < 20; ++k) {
    w.addOdometry(keyframe(k, xy(k, 0), xy(k == 0 ? 0.0 : 1.0, 0.0)), k, xy(0, 0));
    w.prune({});
  }
  ASSERT_EQ(w.keyframes().size(), 4u);
  EXPECT_EQ(w.keyframes().front().serial, 16);
  ceres::Problem p;
  w.addToProblem(p);
  EXPECT_TRUE(p.IsParameterBlockConstant(w.keyframes().front().pose.data()));
  EXPECT_FALSE(p.IsParameterBlockConstant(w.keyframes().back().pose.data()));
  EXPECT_EQ(p.NumResidualBlocks(), 3);  // odometry factors inside the window only
}

TEST(EgoKeyframeWindow, UnusableOdometryFallsBackToThePrediction) {
  EgoKeyframeWindow w(JointConfig{}, 2);
  const EgoAnchor a0 = w.addOdometry(keyframe(0, xy(0, 0), xy(0, 0)), 0, xy(0, 0));
  OdometryResult bad = keyframe(1, xy(1, 0), xy(1, 0));
  bad.T_world_ego.translation().x() = std::nan("");
  const EgoAnchor a1 = w.addOdometry(bad, 1, xy(0.9, 0.0));
  EXPECT_FALSE(a1.odometry_valid);
  EXPECT_EQ(a1.block, a0.block);
  EXPECT_NEAR(a1.T_kf_ego.translation().x(), 0.9, 1e-12);
  // The chain continues with the next good keyframe (loosely tied, relative to keyframe 0).
  const EgoAnchor a2 = w.addOdometry(keyframe(2, xy(2, 0), xy(1, 0)), 2, xy(0, 0));
  EXPECT_TRUE(a2.new_keyframe);
  EXPECT_NEAR(fromEgoPoseBlock(a2.block).translation().x(), 2.0, 1e-12);
}

// joint.max_odometry_sigma_*: a keyframe step the odometry doubts (a starved scan) keeps at most
// the ceiling's sigma on each axis, with its correlations, so objects can only nudge it.
TEST(FlooredOdometryCovariance, CeilingScalesDoubtedAxesAndKeepsCorrelations) {
  JointConfig jc;
  jc.max_odometry_sigma_translation_m = jc.max_odometry_sigma_rotation_rad = 0.0;
  Matrix6d C = Matrix6d::Zero();
  C.diagonal() << 1.0, 1e-8, 1e-8, 1e-4, 1e-12, 1e-12;
  C(0, 3) = C(3, 0) = 0.5 * std::sqrt(C(0, 0) * C(3, 3));
  const Matrix6d unbounded = flooredOdometryCovariance(C, jc);
  EXPECT_NEAR(unbounded(0, 0), 1.0 + 4e-6, 1e-12);
  jc.max_odometry_sigma_translation_m = 0.01;
  jc.max_odometry_sigma_rotation_rad = 0.001;
  const Matrix6d capped = flooredOdometryCovariance(C, jc);
  EXPECT_NEAR(std::sqrt(capped(0, 0)), 0.01, 1e-12);
  EXPECT_NEAR(std::sqrt(capped(3, 3)), 0.001, 1e-12);
  for (int i : {1, 2, 4, 5}) EXPECT_EQ(capped(i, i), unbounded(i, i));  // under the ceiling
  const auto corr = [](const Matrix6d& M) { return M(0, 3) / std::sqrt(M(0, 0) * M(3, 3)); };
  EXPECT_NEAR(corr(capped), corr(unbounded), 1e-12);
  EXPECT_EQ(Eigen::LLT<Matrix6d>(capped).info(), Eigen::Success);
}

TEST(FlooredOdometryCovariance, CeilingUnderAFloorIsRejected) {
  JointConfig jc;
  jc.max_odometry_sigma_translation_m = 0.5 * jc.min_odometry_sigma_forward_m;
  EXPECT_THROW(validateJointConfig(jc), std::invalid_argument);
  jc.max_odometry_sigma_translation_m = 0.0;
  jc.max_odometry_sigma_rotation_rad = -1.0;
  EXPECT_THROW(validateJointConfig(jc), std::invalid_argument);
  jc.max_odometry_sigma_rotation_rad = jc.min_odometry_sigma_yaw_rad;
  EXPECT_NO_THROW(validateJointConfig(jc));
}

}  // namespace
}  // namespace slammot
