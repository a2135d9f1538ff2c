// The AVX2 shading (sim/src/lidar/shade_avx2.cpp) against the scalar path: every field of the
// scan bit-for-bit, on moving and turning boxes, a moving and turning sensor, with and without
// motion compensation.

#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "shade_avx2.hpp"  // sim/src/lidar
#include "sim/lidar/lidar_scanner.hpp"
#include "sim/lidar/scene.hpp"
#include "test_boxes.hpp"

namespace slammot::sim {
namespace {

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// A ground and a wall around the sensor.
StaticWorld testWorld() {
  StaticWorld w;
  w.ground_z_m = -1.73;
  w.ground_min_m = {-150, -150};
  w.ground_max_m = {150, 150};
  Building wall;
  wall.footprint_m = {{20, -30}, {20, 30}, {22, 30}, {22, -30}};
  wall.base_z_m = -1.73;
  wall.height_m = 8.0;
  w.buildings.push_back(wall);
  return w;
}

/// Boxes around the sensor, moving and turning over the sweep.
std::vector<SceneObject> testObjects() {
  std::vector<SceneObject> objects;
  for (int i = 0; i < 12; ++i) {
    const double a = 0.5 * i, d = 4.0 + 3.0 * i;
    Box3 b0 = test::makeBox(d * std::cos(a), d * std::sin(a), -0.9, 4.5, 1.8, 1.6, 0.3 * i);
    Box3 b1 = b0;
    b1.center_m += Eigen::Vector3d(0.4 * (i % 3), -0.3 * (i % 2), 0.0);
    b1.yaw_rad += 0.02 * (i % 4);
    objects.push_back({i, b0, b1});
  }
  return objects;
}

ScanResult scanWith(const Scene& scene, const LidarScanner& scanner, bool avx2) {
  setAvx2Shading(avx2);
  Eigen::Isometry3d T0 = Eigen::Isometry3d::Identity(), T1 = T0;
  T1.translation() = Eigen::Vector3d(1.0, 0.2, 0.01);
  T1.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ScanResult scan;
  scanner.scan(scene, T0, T1, 17, scan);
  setAvx2Shading(true);
  return scan;
}

TEST(LidarShading, Avx2PathIsBitIdenticalToScalar) {
  if (!haveAvx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  Scene scene(testWorld());
  scene.setObjects(testObjects());
  for (bool motion_compensated : {false, true}) {
    LidarConfig config = hdl64eConfig();
    config.motion_compensated = motion_compensated;
    const LidarScanner scanner(config);
    const ScanResult a = scanWith(scene, scanner, false), b = scanWith(scene, scanner, true);
    ASSERT_GT(a.points.size(), 50000u);
    EXPECT_TRUE(sameBytes(a.points.xyz_m, b.points.xyz_m));
    EXPECT_TRUE(sameBytes(a.points.intensity, b.points.intensity));
    EXPECT_TRUE(sameBytes(a.points.time_offset_s, b.points.time_offset_s));
    EXPECT_TRUE(sameBytes(a.points.ring, b.points.ring));
    EXPECT_TRUE(sameBytes(a.hit_id, b.hit_id));
    EXPECT_TRUE(sameBytes(a.ray_hit, b.ray_hit));
    EXPECT_TRUE(sameBytes(a.ray_range_m, b.ray_range_m));
  }
}

}  // namespace
}  // namespace slammot::sim
