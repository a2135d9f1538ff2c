// LidarScanner against analytic geometry: point counts and ranges on a box, sweep motion.

#include <cmath>

#include <gtest/gtest.h>

#include "sim/lidar/lidar_scanner.hpp"
#include "sim/lidar/scene.hpp"
#include "slammot/core/ground_truth.hpp"
#include "test_boxes.hpp"

namespace slammot::sim {
namespace {

/// A world with nothing in reach but what a test adds (ground far below the 120 m range).
StaticWorld emptyWorld() {
  StaticWorld w;
  w.ground_z_m = -80.0;
  return w;
}

LidarConfig exactSensor() {
  LidarConfig c = hdl64eConfig();
  c.range_noise_sigma_m = 0.0;
  c.dropout_probability = 0.0;
  c.weak_dropout_probability = 0.0;
  return c;
}

using test::makeBox;

TEST(LidarScanner, BoxFacePointCountAndRangesMatchGeometry) {
  Scene scene(emptyWorld());
  // Front face at x = 10 m, y in [-2, 2], z in [-1, 1] (sensor at the origin).
  scene.setObjects({{7, makeBox(10.5, 0, 0, 1, 4, 2), makeBox(10.5, 0, 0, 1, 4, 2)}});
  const LidarScanner scanner(exactSensor());
  ScanResult scan;
  scanner.scan(scene, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), 1, scan);

  int expected = 0;
  for (int c = 0; c < scanner.config().azimuth_steps; ++c)
    for (int r = 0; r < scanner.config().rings(); ++r) {
      const Eigen::Vector3d d = scanner.direction(c, r);
      if (d.x() <= 0) continue;
      const Eigen::Vector3d hit = d * (10.0 / d.x());
      if (std::abs(hit.y()) <= 2.0 && std::abs(hit.z()) <= 1.0) ++expected;
    }
  int on_box = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    ASSERT_EQ(scan.hit_id[i], 7);  // nothing else is in reach
    const Eigen::Vector3f p = scan.points.xyz_m[i];
    EXPECT_NEAR(p.x(), 10.0, 1e-4);
    EXPECT_LE(std::abs(p.y()), 2.0 + 1e-4);
    EXPECT_LE(std::abs(p.z()), 1.0 + 1e-4);
    ++on_box;
  }
  EXPECT_GT(expected, 300);
  EXPECT_NEAR(on_box, expected, 2);  // rays grazing the edges may round either way
}

TEST(LidarScanner, StaticSceneHitsGroundAtMountHeight) {
  StaticWorld w;
  Scene scene(w);
  const LidarScanner scanner(exactSensor());
  ScanResult scan;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = 1.73;
  scanner.scan(scene, T, T, 1, scan);
  ASSERT_GT(scan.points.size(), 60000u);
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    EXPECT_EQ(scan.hit_id[i], kHitGround);
    EXPECT_NEAR(scan.points.xyz_m[i].z(), -1.73, 1e-4);
  }
}

TEST(LidarScanner, SameSeedSameScanOtherSeedOtherNoise) {
  LidarConfig noisy = hdl64eConfig();
  StaticWorld w;
  Scene scene(w);
  scene.setObjects(
      {{0, makeBox(15, 3, 1, 4.5, 1.8, 1.5, 0.3), makeBox(15.5, 3, 1, 4.5, 1.8, 1.5, 0.3)}});
  const LidarScanner scanner(noisy);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = 1.73;
  ScanResult a, b, c;
  scanner.scan(scene, T, T, 42, a);
  scanner.scan(scene, T, T, 42, b);
  scanner.scan(scene, T, T, 43, c);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(a.points.xyz_m, b.points.xyz_m);
  EXPECT_EQ(a.points.intensity, b.points.intensity);
  EXPECT_EQ(a.hit_id, b.hit_id);
  EXPECT_NE(a.points.xyz_m, c.points.xyz_m);
  // ~2% random drop-out plus weak returns.
  EXPECT_LT(a.points.size(), 0.99 * scanner.config().raysPerScan());
  for (float i : a.points.intensity) {
    EXPECT_GE(i, 0.0f);
    EXPECT_LE(i, 1.0f);
  }
}

TEST(LidarScanner, EgoMotionDistortsExactlyAsTheSweepTimeImplies) {
  StaticWorld w = emptyWorld();
  w.obstacles.push_back(makeBox(30.5, 0, 0, 1, 200, 100));  // wall, face at x = 30
  Scene scene(w);
  const LidarScanner scanner(exactSensor());
  const double v = 15.0;
  Eigen::Isometry3d T1 = Eigen::Isometry3d::Identity();
  T1.translation().x() = v * scanner.config().sweepPeriod_s();
  ScanResult still, moving, compensated;
  scanner.scan(scene, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), 1, still);
  scanner.scan(scene, Eigen::Isometry3d::Identity(), T1, 1, moving);
  LidarConfig compensating = exactSensor();
  compensating.motion_compensated = true;
  LidarScanner(compensating).scan(scene, Eigen::Isometry3d::Identity(), T1, 1, compensated);
  ASSERT_GT(moving.points.size(), 10000u);
  ASSERT_EQ(moving.points.size(), compensated.points.size());  // same rays, same noise
  const int R = scanner.config().rings(), N = scanner.config().azimuth_steps;
  int compared = 0;
  for (std::size_t j = 0; j < moving.points.size(); ++j) {
    // The point's ray: column from its firing time, ring from the cloud.
    const double t = moving.points.time_offset_s[j];
    const int c = static_cast<int>(std::lround(t / scanner.config().sweepPeriod_s() * N));
    const int r = moving.points.ring[j];
    const std::size_t k = static_cast<std::size_t>(c) * R + static_cast<std::size_t>(r);
    // Near 120 m the moving sensor reaches a little more of the wall; compare rays both hit.
    if (moving.ray_hit[k] != kHitObstacle || still.ray_hit[k] != kHitObstacle) continue;
    ASSERT_EQ(compensated.points.ring[j], r);
    const Eigen::Vector3d d = scanner.direction(c, r);
    // The column fires from x = v t: the wall is v t nearer along x.
    EXPECT_NEAR(still.ray_range_m[k], 30.0 / d.x(), 2e-3);
    EXPECT_NEAR(moving.ray_range_m[k], (30.0 - v * t) / d.x(), 2e-3);
    // Raw points are in the sensor frame at firing time: the wall is v t nearer.
    EXPECT_NEAR(moving.points.xyz_m[j].x(), 30.0 - v * t, 2e-3);
    // Motion-compensated into the sweep-start frame the wall stays where it is.
    EXPECT_NEAR(compensated.points.xyz_m[j].x(), 30.0, 2e-3);
    ++compared;
  }
  EXPECT_GT(compared, 10000);
  for (std::size_t i = 0; i < moving.points.size(); ++i) {
    EXPECT_GE(moving.points.time_offset_s[i], 0.0f);
    EXPECT_LT(moving.points.time_offset_s[i], 0.1f);
  }
}

TEST(LidarScanner, MovingObjectIsHitWhereItIsAtTheFiringTime) {
  Scene scene(emptyWorld());
  // A car crossing left to right at 15 m/s, 12 m ahead, during the sweep.
  const Box3 b0 = makeBox(12, 1.0, 0, 4.5, 1.8, 1.5, -1.5707963),
             b1 = makeBox(12, -0.5, 0, 4.5, 1.8, 1.5, -1.5707963);
  scene.setObjects({{3, b0, b1}});
  const LidarScanner scanner(exactSensor());
  ScanResult scan;
  scanner.scan(scene, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), 1, scan);
  int n = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.hit_id[i] != 3) continue;
    const double s = scan.points.time_offset_s[i] / 0.1;
    Box3 at = b0;
    at.center_m = (1 - s) * b0.center_m + s * b1.center_m;
    EXPECT_TRUE(at.contains(scan.points.xyz_m[i].cast<double>(), 2e-3));
    Box3 other = b0;  // and mostly not where it was at sweep start
    other.center_m = b1.center_m + (b1.center_m - b0.center_m);
    EXPECT_FALSE(other.contains(scan.points.xyz_m[i].cast<double>(), -0.05));
    ++n;
  }
  EXPECT_GT(n, 200);
}

TEST(LidarConfig, PresetsLoadAndTheHdl64ePresetIsTheBuiltInTable) {
  for (const char* name : {"hdl64e", "vlp16", "hdl32e", "os1-128"}) {
    const LidarConfig c = loadLidarPreset(name);
    EXPECT_EQ(c.name, name);
    EXPECT_NO_THROW(validateLidarConfig(c, name));
  }
  EXPECT_EQ(loadLidarPreset("hdl64e").elevation_deg, hdl64eElevationsDeg());
  EXPECT_EQ(loadLidarPreset("vlp16").rings(), 16);
  EXPECT_EQ(loadLidarPreset("os1-128").rings(), 128);
  EXPECT_THROW(loadLidarPreset("no-such-sensor"), std::invalid_argument);
  const auto e = hdl64eElevationsDeg();
  ASSERT_EQ(e.size(), 64u);
  EXPECT_NEAR(e[0], 1.96, 0.01);
  EXPECT_NEAR(e[31], -8.56, 0.01);
  EXPECT_NEAR(e[63], -24.56, 0.01);
  EXPECT_LT((e[0] - e[31]) / 31, 0.36);   // upper block ~1/3 deg
  EXPECT_GT((e[32] - e[63]) / 31, 0.48);  // lower block ~1/2 deg
}

}  // namespace
}  // namespace slammot::sim
