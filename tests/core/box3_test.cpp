#include "slammot/core/box3.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "slammot/core/angles.hpp"
#include "slammot/core/se3.hpp"

namespace slammot {
namespace {

TEST(Angles, WrapIntoHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2.0 * M_PI, 1e-12);
  EXPECT_NEAR(angleDiff(0.1, 2.0 * M_PI - 0.1), 0.2, 1e-12);
}

TEST(Box3, CornersAreCounterClockwiseFromFrontLeft) {
  Box3 b;
  b.center_m = {1.0, 2.0, 0.0};
  b.length_m = 4.0;
  b.width_m = 2.0;
  b.yaw_rad = M_PI / 2.0;  // heading +y
  const auto c = b.cornersBev();
  EXPECT_NEAR(c(0, 0), 0.0, 1e-12);  // front-left = centre + 2 y - 1 x
  EXPECT_NEAR(c(1, 0), 4.0, 1e-12);
  EXPECT_NEAR(c(0, 2), 2.0, 1e-12);  // rear-right
  EXPECT_NEAR(c(1, 2), 0.0, 1e-12);
}

TEST(Box3, ContainsHonoursYawAndMargin) {
  Box3 b;
  b.length_m = 4.0;
  b.width_m = 2.0;
  b.height_m = 1.5;
  b.yaw_rad = M_PI / 2.0;
  EXPECT_TRUE(b.contains({0.0, 1.9, 0.0}));
  EXPECT_FALSE(b.contains({1.9, 0.0, 0.0}));
  EXPECT_TRUE(b.contains({1.05, 0.0, 0.0}, 0.1));
  EXPECT_FALSE(b.contains({0.0, 0.0, 0.8}));
}

TEST(Box3, TransformRotatesCentreAndYaw) {
  Box3 b;
  b.center_m = {1.0, 0.0, 0.5};
  b.yaw_rad = 0.2;
  const auto T = poseFromXyzRpy(10.0, 0.0, 0.0, 0.0, 0.0, M_PI / 2.0);
  const Box3 w = transformBox(T, b);
  EXPECT_NEAR(w.center_m.x(), 10.0, 1e-12);
  EXPECT_NEAR(w.center_m.y(), 1.0, 1e-12);
  EXPECT_NEAR(w.yaw_rad, 0.2 + M_PI / 2.0, 1e-12);
  const Box3 back = transformBox(T.inverse(), w);
  EXPECT_NEAR((back.center_m - b.center_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR(back.yaw_rad, b.yaw_rad, 1e-12);
}

}  // namespace
}  // namespace slammot
