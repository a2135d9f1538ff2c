#include "slammot/core/se3.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace slammot {
namespace {

TEST(SE3, ExpLogRoundTrip) {
  Vector6d xi;
  xi << 1.0, -2.0, 0.5, 0.3, -0.2, 1.1;
  const auto T = expSE3(xi);
  EXPECT_TRUE(isValidPose(T));
  EXPECT_NEAR((logSE3(T) - xi).norm(), 0.0, 1e-9);
}

TEST(SE3, ExpOfPureTranslationIsTranslation) {
  Vector6d xi = Vector6d::Zero();
  xi.head<3>() << 1.0, 2.0, 3.0;
  const auto T = expSE3(xi);
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(rotationAngle(T), 0.0, 1e-12);
}

TEST(SE3, YawAndRotationAngle) {
  const auto T = poseFromXyzRpy(0, 0, 0, 0, 0, 0.7);
  EXPECT_NEAR(yawOf(T), 0.7, 1e-12);
  EXPECT_NEAR(rotationAngle(T), 0.7, 1e-12);
}

TEST(SE3, InvalidPoseDetected) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().x() = std::nan("");
  EXPECT_FALSE(isValidPose(T));
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  S.linear()(0, 0) = 2.0;
  EXPECT_FALSE(isValidPose(S));
  EXPECT_TRUE(isValidPose(Eigen::Isometry3d::Identity()));
}

}  // namespace
}  // namespace slammot
