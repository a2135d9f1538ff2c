// CTRV prediction (Sec. III-C): the omega -> 0 limit is constant velocity, turns close circles.

#include <cmath>

#include <gtest/gtest.h>

#include "slammot/tracking/ctrv.hpp"

namespace slammot {
namespace {

CtrvState makeState(double x, double y, double yaw, double v, double omega) {
  CtrvState s;
  s.pose = {x, y, 0.7, yaw};
  s.velocity = {v, omega};
  return s;
}

TEST(Ctrv, ZeroTurnRateEqualsConstantVelocity) {
  for (double yaw : {-2.5, -0.3, 0.0, 1.1, 3.0}) {
    const CtrvState s = makeState(1.0, -2.0, yaw, 12.5, 0.0);
    const CtrvState p = predictCtrv(s, 0.1);
    EXPECT_NEAR(p.x(), 1.0 + 1.25 * std::cos(yaw), 1e-12);
    EXPECT_NEAR(p.y(), -2.0 + 1.25 * std::sin(yaw), 1e-12);
    EXPECT_DOUBLE_EQ(p.z(), 0.7);
    EXPECT_NEAR(p.yaw(), yaw, 1e-12);
    EXPECT_DOUBLE_EQ(p.v(), 12.5);
  }
}

TEST(Ctrv, SmallTurnRateIsContinuousAcrossTheSeriesSwitch) {
  // Just below and above |omega dt| = 1e-4 (series vs closed form) the positions agree.
  const CtrvState a = predictCtrv(makeState(0, 0, 0.4, 10.0, 0.99e-3), 0.1);
  const CtrvState b = predictCtrv(makeState(0, 0, 0.4, 10.0, 1.01e-3), 0.1);
  EXPECT_NEAR(a.x(), b.x(), 1e-6);
  EXPECT_NEAR(a.y(), b.y(), 1e-6);
  const CtrvState tiny = predictCtrv(makeState(0, 0, 0.4, 10.0, 1e-9), 0.1);
  const CtrvState cv = predictCtrv(makeState(0, 0, 0.4, 10.0, 0.0), 0.1);
  EXPECT_NEAR(tiny.x(), cv.x(), 1e-9);  // the true effect is 0.5 v omega dt^2 = 5e-11
  EXPECT_NEAR(tiny.y(), cv.y(), 1e-9);
}

TEST(Ctrv, ConstantTurnFollowsTheCircle) {
  // v = 5 m/s, omega = 0.5 rad/s: radius 10 m, centre to the left of the heading.
  CtrvState s = makeState(0, 0, 0.0, 5.0, 0.5);
  const Eigen::Vector2d centre(0.0, 10.0);
  for (int k = 0; k < 40; ++k) {
    s = predictCtrv(s, 0.1);
    EXPECT_NEAR((Eigen::Vector2d(s.x(), s.y()) - centre).norm(), 10.0, 1e-9);
  }
  EXPECT_NEAR(s.yaw(), 2.0, 1e-9);
  // Whole circle in one step returns to the start.
  const CtrvState full = predictCtrv(makeState(3, 4, 0.2, 5.0, 0.5), 4.0 * M_PI);
  EXPECT_NEAR(full.x(), 3.0, 1e-9);
  EXPECT_NEAR(full.y(), 4.0, 1e-9);
}

TEST(Ctrv, ProcessNoiseGrowsWithTheStep) {
  const CtrvNoiseConfig noise;
  const Eigen::Matrix4d a = ctrvMotionSqrtInformation(noise, 0.1);
  const Eigen::Matrix4d b = ctrvMotionSqrtInformation(noise, 0.4);
  EXPECT_NEAR(a(0, 0), 1.0 / (noise.sigma_xy_m_per_sqrt_s * std::sqrt(0.1)), 1e-12);
  EXPECT_NEAR(a(0, 0) / b(0, 0), 2.0, 1e-12);  // sigma ~ sqrt(dt)
  const Eigen::Matrix2d v = velocitySqrtInformation(noise, 0.1);
  EXPECT_NEAR(v(1, 1), 1.0 / (noise.sigma_omega_radps_per_sqrt_s * std::sqrt(0.1)), 1e-12);
}

}  // namespace
}  // namespace slammot
