// Keyframe selection and covariance composition; the adaptive threshold model.

#include <gtest/gtest.h>

#include "slammot/core/se3.hpp"
#include "slammot/odometry/adaptive_threshold.hpp"
#include "slammot/odometry/keyframe_tracker.hpp"

namespace slammot {
namespace {

Matrix6d stepCov() {
  Vector6d s;
  s << 0.01, 0.01, 0.01, 0.001, 0.001, 0.001;
  return s.cwiseAbs2().asDiagonal();
}

TEST(KeyframeTracker, SelectsByDistanceAndChainsRelativePoses) {
  KeyframeTracker kf({1.0, 10.0, 0.0});
  Eigen::Isometry3d T_world_kf = Eigen::Isometry3d::Identity();
  int keyframes = 0;
  double last_trace = 0.0;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Isometry3d T = poseFromXyzRpy(0.3 * i, 0.01 * i * i, 0.0, 0.0, 0.0, 0.02 * i);
    OdometryResult r;
    kf.addFrame(T, stepCov(), stepCov(), 0.1 * i, true, &r);
    if (i == 0) {
      EXPECT_TRUE(r.is_keyframe);
      EXPECT_EQ(r.keyframe_index, 0);
    }
    if (r.is_keyframe) {
      ++keyframes;
      T_world_kf = T_world_kf * r.T_prevkf_kf;
      EXPECT_TRUE(T_world_kf.isApprox(T, 1e-9));
      if (i > 0) {
        EXPECT_GE(r.T_prevkf_kf.translation().norm(), 1.0);
        EXPECT_TRUE(r.covariance_prevkf_kf.isApprox(r.covariance_prevkf_kf.transpose()));
        EXPECT_GT(r.covariance_prevkf_kf.ldlt().vectorD().minCoeff(), 0.0);
        // At least 3 steps' floors (steps of 0.3-0.5 m over >= 1 m): the variances add up.
        EXPECT_GE(r.covariance_prevkf_kf(0, 0), 2.9e-4);
      }
      last_trace = 0.0;
    } else {
      EXPECT_TRUE((T_world_kf * r.T_kf_ego).isApprox(T, 1e-9));
      EXPECT_GT(r.covariance_kf_ego.trace(), last_trace);  // grows since the keyframe
      last_trace = r.covariance_kf_ego.trace();
    }
    EXPECT_EQ(r.keyframe_index, keyframes - 1);
  }
  EXPECT_EQ(keyframes, kf.numKeyframes());
  EXPECT_GE(keyframes, 5);
}

TEST(KeyframeTracker, UnregisteredScansNeverBecomeKeyframesAndTimeTriggers) {
  KeyframeTracker kf({1.0, 0.2, 0.5});
  OdometryResult r;
  kf.addFrame(Eigen::Isometry3d::Identity(), stepCov(), stepCov(), 0.0, false, &r);
  EXPECT_FALSE(r.is_keyframe);
  EXPECT_EQ(r.keyframe_index, -1);
  kf.addFrame(Eigen::Isometry3d::Identity(), stepCov(), stepCov(), 0.1, true, &r);
  EXPECT_TRUE(r.is_keyframe);
  EXPECT_EQ(r.keyframe_index, 0);
  kf.addFrame(poseFromXyzRpy(5, 0, 0, 0, 0, 0), stepCov(), stepCov(), 0.2, false, &r);
  EXPECT_FALSE(r.is_keyframe);  // far, but not registered
  kf.addFrame(poseFromXyzRpy(5, 0, 0, 0, 0, 0), stepCov(), stepCov(), 0.3, true, &r);
  EXPECT_TRUE(r.is_keyframe);
  kf.addFrame(poseFromXyzRpy(5, 0, 0, 0, 0, 0), stepCov(), stepCov(), 0.5, true, &r);
  EXPECT_FALSE(r.is_keyframe);
  kf.addFrame(poseFromXyzRpy(5, 0, 0, 0, 0, 0), stepCov(), stepCov(), 0.85, true, &r);
  EXPECT_TRUE(r.is_keyframe);  // standing still: the time criterion
  EXPECT_EQ(r.keyframe_index, 2);
}

TEST(AdaptiveThreshold, RmsOfPredictionCorrectionsAboveMinMotion) {
  AdaptiveThreshold th(2.0, 0.1, 100.0, 0.05);
  EXPECT_DOUBLE_EQ(th.sigma(), 2.0);
  th.update(poseFromXyzRpy(0.3, 0.4, 0, 0, 0, 0), 0.05);  // too little motion: ignored
  EXPECT_DOUBLE_EQ(th.sigma(), 2.0);
  th.update(poseFromXyzRpy(0.3, 0.4, 0, 0, 0, 0), 1.0);
  EXPECT_NEAR(th.sigma(), 0.5, 1e-12);
  th.update(poseFromXyzRpy(0, 0, 0, 0, 0, 0.001), 1.0);  // 2 * 100 * sin(0.0005) = 0.1
  EXPECT_NEAR(th.sigma(), std::sqrt((0.25 + 0.01) / 2.0), 1e-6);
  th.update(Eigen::Isometry3d::Identity(), 1.0);
  th.update(Eigen::Isometry3d::Identity(), 1.0);
  th.update(Eigen::Isometry3d::Identity(), 1.0);
  EXPECT_GE(th.sigma(), 0.05);
}

}  // namespace
}  // namespace slammot
