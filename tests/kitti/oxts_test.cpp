#include "eval/kitti/oxts.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "eval/kitti/calib.hpp"
#include "eval/kitti/oxts_writer.hpp"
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
  text += oxtsLine(lat0, lon0 + 1e-4, 112.5, 0, 0, 0);           // east, up 0.5 m
  text += oxtsLine(lat0 + 1e-4, lon0, 112.0, 0, 0, M_PI / 2.0);  // north, facing north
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
  EXPECT_TRUE(
      poses[3].linear().isApprox(poseFromXyzRpy(0, 0, 0, 0.05, -0.02, 0.3).linear(), 1e-12));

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
  expectParseError([&] { parseOxts(good + good + "\n" + good.substr(0, 9) + "\n", "o"); }, "o", 4,
                   1, "found 1");
}

/// Largest rotation-matrix entry difference: ~ the angle between, without the 1.5e-8 rad floor
/// of acos near 1 that rotationAngle has.
double rotationDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.linear() - b.linear()).cwiseAbs().maxCoeff();
}

/// A 1.2 km drive in the local east-north-up world: a curve with climbing, banking and pitching,
/// far enough from the start for the Mercator scale to matter.
std::vector<Eigen::Isometry3d> curvedDrive(std::vector<double>& stamps_s) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 120; ++i) {
    const double t = 0.1 * i, yaw = 0.4 + 0.02 * i;
    stamps_s.push_back(100.0 + t);
    poses.push_back(poseFromXyzRpy(-300.0 + 10.0 * i * std::cos(yaw),
                                   250.0 + 10.0 * i * std::sin(yaw), 3.0 + 0.05 * i,
                                   0.02 * std::sin(t), -0.03 * std::cos(t), yaw));
  }
  return poses;
}

// What the writer writes, the devkit conversion (oxtsToImuPoses) reads back as the same poses:
// %.12f degrees is 1e-7 m on the ground and %.6f m of altitude 5e-7 m, so 2e-6 m; %.12f rad
// angles round to 5e-13 rad, so 1e-9 rad.
TEST(KittiOxts, WrittenRecordsReadBackAsThePoses) {
  std::vector<double> stamps;
  const auto T_world_imu = curvedDrive(stamps);
  test::TempDir dir("oxts_write");
  writeOxts(dir.path() / "0000.txt", imuPosesToOxts(T_world_imu, stamps));
  const auto records = readOxts(dir.path() / "0000.txt");
  ASSERT_EQ(records.size(), T_world_imu.size());
  EXPECT_NEAR(records[0].lat_deg, 49.011, 1e-12);
  EXPECT_NEAR(records[0].lon_deg, 8.4236, 1e-12);
  EXPECT_NEAR(records[0].alt_m, 112.0, 1e-6);
  const auto poses = oxtsToImuPoses(records);
  double worst_m = 0.0, worst_rad = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Isometry3d truth = T_world_imu[0].inverse() * T_world_imu[i];
    worst_m = std::max(worst_m, (poses[i].translation() - truth.translation()).norm());
    worst_rad = std::max(worst_rad, rotationDifference(poses[i], truth));
  }
  EXPECT_LT(worst_m, 2e-6);
  EXPECT_LT(worst_rad, 1e-9);
  EXPECT_GT((T_world_imu.back().translation() - T_world_imu[0].translation()).norm(), 1000.0);
  // The motion columns: 100 m/s along the heading at the middle, gravity on the up axes.
  const OxtsRecord& mid = records[60];
  EXPECT_NEAR(std::hypot(mid.values[6], mid.values[7]), std::hypot(100.0, 10.0 * 60 * 0.2), 1.0);
  EXPECT_GT(mid.values[8], 99.0);           // vf
  EXPECT_NEAR(mid.values[10], 0.5, 1e-6);   // vu: 0.05 m per 0.1 s
  EXPECT_NEAR(mid.values[16], 9.81, 1e-6);  // au
  EXPECT_NEAR(mid.values[22], 0.2, 2e-3);   // wu: yaw rate 0.02 rad per 0.1 s (+ roll x pitch)
}

// The export's path: LiDAR poses through Tr_imu_velo and back through oxtsToLidarPoses.
TEST(KittiOxts, LidarPosesRoundTripThroughTheImuMount) {
  std::vector<double> stamps;
  const auto T_world_velo = curvedDrive(stamps);
  KittiCalib calib;  // a mount turned a little, as real KITTI's is, and moved like the export's
  calib.Tr_imu_velo = poseFromXyzRpy(-0.81, 0.32, -0.80, 0.01, -0.02, 0.015).matrix().topRows<3>();
  const auto text = formatOxts(lidarPosesToOxts(T_world_velo, stamps, calib));
  const auto poses = oxtsToLidarPoses(parseOxts(text, "oxts"), calib);
  ASSERT_EQ(poses.size(), T_world_velo.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Isometry3d truth = T_world_velo[0].inverse() * T_world_velo[i];
    EXPECT_LT((poses[i].translation() - truth.translation()).norm(), 2e-6) << i;
    EXPECT_LT(rotationDifference(poses[i], truth), 1e-9) << i;
  }
}

TEST(KittiOxts, WriterRejectsMismatchedOrUnorderedStamps) {
  std::vector<double> stamps;
  const auto poses = curvedDrive(stamps);
  EXPECT_THROW(imuPosesToOxts(poses, std::vector<double>(3, 0.0)), std::invalid_argument);
  stamps[5] = stamps[4];
  EXPECT_THROW(imuPosesToOxts(poses, stamps), std::invalid_argument);
}

}  // namespace
}  // namespace slammot::eval
