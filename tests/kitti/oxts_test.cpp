#include "eval/kitti/oxts.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "eval/kitti/calib.hpp"
#include "kitti_test_util.hpp"
#include "slammot/core/se3.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

using slammot::test::expectParseError;

/// A 30-column oxts line; the tail (velocities, accuracies, modes) is plausible filler.
std::string oxtsLine(double lat, double lon, double alt, double roll, double pitch, double yaw) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "%.12f %.12f %.6f %.9f %.9f %.9f 1.2 0.3 10.0 0.0 0.01 0.1 0.2 9.8 0.1 0.2 9.8 "
                "0.001 0.002 0.003 0.001 0.002 0.003 0.05 0.02 4 10 4 4 0\n",
                lat, lon, alt, roll, pitch, yaw);
  return buf;
}

TEST(KittiOxts, DevkitConversionOnASyntheticDrive) {
  const double lat0 = 49.011;  // Karlsruhe
  const double lon0 = 8.4236;
  std::string text = oxtsLine(lat0, lon0, 112.0, 0, 0, 0);
  text += oxtsLine(lat0, lon0 + 1e-4, 112.5, 0, 0, 0);            // east, up 0.5 m
  text += oxtsLine(lat0 + 1e-4, lon0, 112.0, 0, 0, M_PI / 2.0);   // north, facing north
  text += oxtsLine(lat0, lon0, 112.0, 0.05, -0.02, 0.3);
  test::TempDir dir("oxts");
  test::writeText(dir.path() / "0000.txt", text);
  const auto records = readOxts(dir.path() / "0000.txt");
  ASSERT_EQ(records.size(), 4u);
  EXPECT_DOUBLE_EQ(records[1].values[8], 10.0);
  const auto poses = oxtsToImuPoses(records);
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_TRUE(poses[0].isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  // Mercator with scale cos(lat0): east 1e-4 deg = cos(lat0) * 1e-4 * pi/180 * 6378137 m.
  const double east_m = std::cos(lat0 * M_PI / 180.0) * 1e-4 * M_PI / 180.0 * 6378137.0;
  EXPECT_NEAR(poses[1].translation().x(), east_m, 1e-6);
  EXPECT_NEAR(poses[1].translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(poses[1].translation().z(), 0.5, 1e-9);
  // North 1e-4 deg of latitude is ~11.1 m on the ground, scaled by cos(lat0) / cos(lat) ~ 1.
  EXPECT_NEAR(poses[2].translation().y(), 11.12, 0.02);
  EXPECT_NEAR(yawOf(poses[2]), M_PI / 2.0, 1e-9);
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  EXPECT_TRUE(poses[3].linear().isApprox(poseFromXyzRpy(0, 0, 0, 0.05, -0.02, 0.3).linear(), 1e-12));

  if (std::filesystem::exists(test::kittiDir() / "calib/0000.txt")) {
    const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
    const auto lidar = oxtsToLidarPoses(records, calib);
    ASSERT_EQ(lidar.size(), 4u);
    EXPECT_TRUE(lidar[0].isApprox(Eigen::Isometry3d::Identity(), 1e-9));
    // The IMU and the LiDAR are both x-forward, z-up and nearly aligned: same motion, up to the
    // lever arm of the 0.8 m mount offset under the 90 degree turn.
    EXPECT_NEAR(lidar[1].translation().x(), east_m, 0.01);
    EXPECT_NEAR(yawOf(lidar[2]), M_PI / 2.0, 0.01);
  }
}

TEST(KittiOxts, NeedsTrImuVeloForLidarPoses) {
  KittiCalib calib;
  EXPECT_THROW(oxtsToLidarPoses(parseOxts(oxtsLine(49, 8, 100, 0, 0, 0), "o"), calib),
               std::invalid_argument);
}

TEST(KittiOxts, CorruptFilesAreNamedErrors) {
  const std::string good = oxtsLine(49, 8, 100, 0, 0, 0);
  const std::string cut = good.substr(0, good.rfind(' '));  // 29 columns
  expectParseError([&] { parseOxts(good + cut, "o"); }, "o", 2, 1, "expected 30 columns, found 29");
  std::string text = good;
  text.replace(0, 2, "4x");
  expectParseError([&] { parseOxts(text, "o"); }, "o", 1, 1, "'4x.000000000000'");
  expectParseError([&] { parseOxts("\n", "o"); }, "o", 1, 1, "empty oxts file");
  expectParseError([&] { parseOxts(good + good + "\n" + good.substr(0, 9) + "\n", "o"); }, "o", 4, 1,
                   "found 1");
}

}  // namespace
}  // namespace slammot::eval
