// The whole odometry on synthetic sweeps: known motion recovered, degenerate scans, dynamic-point
// removal, deskew while moving.

#include "slammot/odometry/lidar_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "slammot/core/se3.hpp"
#include "synthetic_scene.hpp"

namespace slammot {
namespace {

/// Sensor on an arc: speed v_mps, yaw rate w_radps, from (x0, 0, 1.73) heading +x.
Eigen::Isometry3d arcPose(double t, double v_mps, double w_radps, double x0 = 0.0) {
  const double yaw = w_radps * t;
  const double x = std::abs(w_radps) < 1e-9 ? v_mps * t : v_mps / w_radps * std::sin(yaw);
  const double y = std::abs(w_radps) < 1e-9 ? 0.0 : v_mps / w_radps * (1.0 - std::cos(yaw));
  return poseFromXyzRpy(x0 + x, y, 1.73, 0.0, 0.0, yaw);
}

double translationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.inverse() * b).translation().norm();
}

TEST(LidarOdometry, RecoversKnownMotionBetweenTwoScans) {
  const auto scene = test::makeStreetScene(3, 60.0);
  const Eigen::Isometry3d T_a = poseFromXyzRpy(10.0, 0.3, 1.73, 0.0, 0.0, 0.02);
  const Eigen::Isometry3d T_b = poseFromXyzRpy(11.2, 0.1, 1.75, 0.005, -0.005, 0.08);
  std::mt19937 rng(1);
  const PointCloud scan_a = test::castSweep(
      scene, [&](double) { return T_a; }, 0.0, test::smallPattern(), rng);
  const PointCloud scan_b = test::castSweep(
      scene, [&](double) { return T_b; }, 0.1, test::smallPattern(), rng);
  LidarOdometry odom(OdometryConfig{}, T_a);
  const OdometryResult r0 = odom.registerScan(scan_a, 0.0);
  EXPECT_EQ(r0.status, OdometryStatus::kFirstScan);
  EXPECT_TRUE(r0.converged);
  EXPECT_TRUE(r0.is_keyframe);
  EXPECT_TRUE(r0.T_world_ego.isApprox(T_a));
  const OdometryResult r1 = odom.registerScan(scan_b, 0.1);
  ASSERT_TRUE(r1.converged) << static_cast<int>(r1.status);
  const Eigen::Isometry3d err = T_b.inverse() * r1.T_world_ego;
  EXPECT_LT(err.translation().norm(), 0.03);
  EXPECT_LT(rotationAngle(err), 0.1 * M_PI / 180.0);
  EXPECT_TRUE(r1.is_keyframe);  // moved 1.2 m
  EXPECT_EQ(r1.keyframe_index, 1);
  EXPECT_TRUE((T_a * r1.T_prevkf_kf).isApprox(r1.T_world_ego, 1e-9));
  EXPECT_GT(r1.covariance_prevkf_kf.ldlt().vectorD().minCoeff(), 0.0);
  EXPECT_GT(r1.inliers, 100);
  EXPECT_GT(r1.time_ms, 0.0);
  EXPECT_FALSE(odom.mapPoints().empty());
  EXPECT_FALSE(odom.localMapPoints().empty());
}

TEST(LidarOdometry, DegenerateScansGivePredictionNeverNaN) {
  const auto scene = test::makeStreetScene(4, 40.0);
  std::mt19937 rng(2);
  auto scanAt = [&](double t) {
    return test::castSweep(
        scene, [&](double) { return arcPose(t, 10.0, 0.0); }, t, test::smallPattern(), rng);
  };
  OdometryConfig config;
  config.deskew = false;
  config.dynamic_max_removed_fraction = 1.0;  // a box over everything empties the scan
  LidarOdometry odom(config, arcPose(0.0, 10.0, 0.0));
  // Empty before anything: pose = initial, no keyframe yet.
  const OdometryResult e0 = odom.registerScan(PointCloud{}, -0.1);
  EXPECT_FALSE(e0.converged);
  EXPECT_EQ(e0.status, OdometryStatus::kEmptyScan);
  EXPECT_EQ(e0.keyframe_index, -1);
  EXPECT_TRUE(e0.T_world_ego.isApprox(arcPose(0.0, 10.0, 0.0)));
  ASSERT_TRUE(odom.registerScan(scanAt(0.0), 0.0).converged);
  ASSERT_TRUE(odom.registerScan(scanAt(0.1), 0.1).converged);

  PointCloud nan_scan;
  nan_scan.xyz_m.assign(1000, Eigen::Vector3f(NAN, 1.0f, 2.0f));
  PointCloud inconsistent = scanAt(0.2);
  inconsistent.intensity.resize(3);
  PointCloud inside = scanAt(0.2);
  Box3 everything;
  everything.length_m = everything.width_m = everything.height_m = 1000.0;
  const std::vector<std::pair<PointCloud, std::vector<Box3>>> bad = {
      {PointCloud{}, {}}, {nan_scan, {}}, {inconsistent, {}}, {inside, {everything}}};
  double stamp = 0.2;
  for (const auto& [cloud, boxes] : bad) {
    const Eigen::Isometry3d prev = odom.lastPose();
    const OdometryResult r = odom.registerScan(cloud, stamp, boxes);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.status, OdometryStatus::kEmptyScan);
    EXPECT_TRUE(isValidPose(r.T_world_ego));
    EXPECT_FALSE(r.is_keyframe);
    // Constant velocity: each dropped scan advances by the last step (~1 m along x).
    EXPECT_NEAR((prev.inverse() * r.T_world_ego).translation().x(), 1.0, 0.05);
    EXPECT_TRUE(r.covariance_kf_ego.allFinite());
    stamp += 0.1;
  }
  // Registration resumes on the next good scan.
  const OdometryResult ok = odom.registerScan(scanAt(stamp), stamp);
  EXPECT_TRUE(ok.converged);
  EXPECT_LT(translationError(ok.T_world_ego, arcPose(stamp, 10.0, 0.0)), 0.05);
}

TEST(LidarOdometry, DynamicBoxesKeepTheirPointsOutOfTheMaps) {
  const auto scene = test::makeStreetScene(5, 40.0);
  const Eigen::Isometry3d T = poseFromXyzRpy(5.0, 0.0, 1.73, 0.0, 0.0, 0.0);
  Box3 car_world;
  car_world.center_m = {12.0, -1.5, 0.75};
  car_world.length_m = 4.5;
  car_world.width_m = 1.8;
  car_world.height_m = 1.5;
  car_world.yaw_rad = 0.2;
  const Box3 car_sensor = transformBox(T.inverse(), car_world);
  std::mt19937 rng(3);
  const PointCloud scan = test::castSweep(scene, [&](double) { return T; }, 0.0,
                                          test::smallPattern(), rng, {car_world});
  for (const bool remove : {true, false}) {
    OdometryConfig config;
    config.remove_dynamic = remove;
    config.output_map_voxel_m = 0.05;
    LidarOdometry odom(config, T);
    const OdometryResult r = odom.registerScan(scan, 0.0, {car_sensor});
    int in_local = 0;
    for (const auto& p : odom.localMapPoints())
      in_local += car_world.contains(p.cast<double>(), 0.1) ? 1 : 0;
    int in_output = 0;
    for (const auto& p : odom.mapPoints())
      in_output += car_world.contains(p.cast<double>(), 0.1) ? 1 : 0;
    if (remove) {
      EXPECT_GT(r.points_dynamic, 10);
      EXPECT_EQ(in_local, 0);
      EXPECT_EQ(in_output, 0);
    } else {
      EXPECT_EQ(r.points_dynamic, 0);
      EXPECT_GT(in_local, 10);
      EXPECT_GT(in_output, 10);
    }
  }
}

// False detections around the sensor can cover the near ground: a box set that would leave out
// most of the scan is not believed, and the scan is registered with all its points.
TEST(LidarOdometry, BoxesCoveringMostOfTheScanAreNotBelieved) {
  const auto scene = test::makeStreetScene(7, 40.0);
  Box3 around_sensor;  // on the sensor, larger than its range: every return is inside
  around_sensor.center_m = {0.0, 0.0, 0.0};
  around_sensor.length_m = 300.0;
  around_sensor.width_m = 300.0;
  around_sensor.height_m = 40.0;
  for (const double max_fraction : {0.5, 1.0}) {
    OdometryConfig config;
    config.dynamic_max_removed_fraction = max_fraction;
    auto pose = [](double t) { return arcPose(t, 10.0, 0.0, 5.0); };
    LidarOdometry odom(config, pose(0.0));
    std::mt19937 rng(5);
    int registered = 0;
    for (int k = 0; k < 5; ++k) {
      const PointCloud scan = test::castSweep(scene, pose, 0.1 * k, test::smallPattern(), rng);
      const OdometryResult r = odom.registerScan(scan, 0.1 * k, {around_sensor});
      EXPECT_EQ(r.dynamic_removal_skipped, max_fraction < 1.0) << "frame " << k;
      registered += r.status == OdometryStatus::kOk ? 1 : 0;
    }
    if (max_fraction < 1.0) {
      EXPECT_EQ(registered, 4);  // every scan after the first
    } else {
      EXPECT_EQ(registered, 0);  // the boxes starve the registration
    }
  }
}

// Sweeps taken while moving at 12 m/s and turning at 0.4 rad/s (1.2 m of smear per sweep).
double driftWhileMoving(bool deskew, int frames) {
  const auto scene = test::makeStreetScene(6, 80.0);
  std::mt19937 rng(4);
  OdometryConfig config;
  config.deskew = deskew;
  auto pose = [](double t) { return arcPose(t, 12.0, 0.4, 5.0); };
  LidarOdometry odom(config, pose(0.0));
  double worst = 0.0;
  for (int k = 0; k < frames; ++k) {
    const double stamp = 0.1 * k;
    const PointCloud scan = test::castSweep(scene, pose, stamp, test::smallPattern(), rng);
    const OdometryResult r = odom.registerScan(scan, stamp);
    EXPECT_TRUE(r.converged) << "frame " << k;
    worst = std::max(worst, translationError(r.T_world_ego, pose(stamp)));
  }
  return worst;
}

TEST(LidarOdometry, DeskewCorrectsSweepsTakenWhileMoving) {
  const double with = driftWhileMoving(true, 8);
  const double without = driftWhileMoving(false, 8);
  EXPECT_LT(with, 0.05);
  EXPECT_GT(without, 2.0 * with);
}

TEST(LidarOdometry, RejectsUnusableConfigNamingTheField) {
  OdometryConfig config;
  config.voxel_size_m = 0.0;
  try {
    LidarOdometry odom(config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("voxel_size_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace slammot
