// A 15 s drive through the synthetic street at 10 m/s, weaving between lanes, with moving traffic:
// drift stays under 0.5 % of the distance (issue 5), with and without dynamic-point removal.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "slammot/core/se3.hpp"
#include "slammot/odometry/lidar_odometry.hpp"
#include "synthetic_scene.hpp"

namespace slammot {
namespace {

constexpr double kSpeed_mps = 10.0;

Eigen::Isometry3d egoPose(double t) {
  const double w = 2.0 * M_PI / 8.0;
  const double y = 1.5 * std::sin(w * t);
  const double yaw = std::atan2(1.5 * w * std::cos(w * t), kSpeed_mps);
  return poseFromXyzRpy(kSpeed_mps * t, y, 1.73 + 0.03 * std::sin(3.0 * t),
                        0.005 * std::sin(2.0 * t), 0.005 * std::cos(2.5 * t), yaw);
}

// Oncoming and same-direction traffic as boxes in the world at time t.
std::vector<Box3> traffic(double t) {
  std::vector<Box3> cars;
  for (int i = 0; i < 6; ++i) {
    Box3 b;
    const bool oncoming = i % 2 == 0;
    b.center_m = {oncoming ? 160.0 - 14.0 * t - 25.0 * i : 8.0 + 12.0 * t + 6.0 * i,
                  oncoming ? -2.0 : 2.0, 0.8};
    b.length_m = 4.5;
    b.width_m = 1.9;
    b.height_m = 1.6;
    b.yaw_rad = oncoming ? M_PI : 0.0;
    cars.push_back(b);
  }
  return cars;
}

void runDrive(bool remove_dynamic) {
  const auto scene = test::makeStreetScene(21, 160.0);
  test::ScanPattern pattern;
  pattern.rings = 32;
  pattern.azimuth_steps = 1024;
  std::mt19937 rng(9);
  OdometryConfig config;
  config.remove_dynamic = remove_dynamic;
  LidarOdometry odom(config, egoPose(0.0));
  const int frames = 150;
  double sum_sq = 0.0;
  double worst_ms = 0.0;
  Eigen::Isometry3d last_est = Eigen::Isometry3d::Identity();
  int keyframes = 0;
  for (int k = 0; k < frames; ++k) {
    const double stamp = 0.1 * k;
    const auto cars = traffic(stamp);
    const PointCloud scan = test::castSweep(scene, egoPose, stamp, pattern, rng, cars);
    std::vector<Box3> boxes_sensor;
    for (const Box3& c : cars) boxes_sensor.push_back(transformBox(egoPose(stamp).inverse(), c));
    const OdometryResult r = odom.registerScan(scan, stamp, boxes_sensor);
    ASSERT_TRUE(r.converged) << "frame " << k << " status " << static_cast<int>(r.status)
                             << " iterations " << r.iterations << " inliers " << r.inliers;
    const double e = (egoPose(stamp).translation() - r.T_world_ego.translation()).norm();
    sum_sq += e * e;
    worst_ms = std::max(worst_ms, r.time_ms);
    last_est = r.T_world_ego;
    keyframes += r.is_keyframe ? 1 : 0;
  }
  const double t_end = 0.1 * (frames - 1);
  const double distance = kSpeed_mps * t_end;
  const Eigen::Isometry3d err = egoPose(t_end).inverse() * last_est;
  const double drift = err.translation().norm() / distance;
  const double rmse = std::sqrt(sum_sq / frames);
  std::cout << "[synthetic drive, remove_dynamic=" << remove_dynamic << "] " << distance
            << " m, final drift " << 100.0 * drift << " %, ATE RMSE " << rmse
            << " m, final yaw error " << rotationAngle(err) * 180.0 / M_PI << " deg, keyframes "
            << keyframes << ", worst " << worst_ms << " ms\n";
  EXPECT_LT(drift, 0.005);
  EXPECT_LT(rmse, 0.3);
  EXPECT_EQ(keyframes, odom.numKeyframes());
  EXPECT_GT(keyframes, 100);
}

TEST(SyntheticDrive, DriftUnderHalfPercentWithDynamicRemoval) { runDrive(true); }
TEST(SyntheticDrive, DriftUnderHalfPercentWithoutDynamicRemoval) { runDrive(false); }

}  // namespace
}  // namespace slammot
