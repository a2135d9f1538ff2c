#include "eval/kitti/poses.hpp"

#include <cstdio>

#include <gtest/gtest.h>

#include "eval/kitti/calib.hpp"
#include "kitti_test_util.hpp"
#include "slammot/core/se3.hpp"
#include "test_paths.hpp"

namespace slammot::eval {
namespace {

using slammot::test::expectParseError;

TEST(KittiPoses, ReadsEveryOrbSlamFileWithOnePosePerFrame) {
  SLAMMOT_REQUIRE_KITTI();
  // seqmap.training's last column is the last frame index.
  const int last_frame[21] = {153, 446, 232, 143, 313, 296, 269, 799, 389,  802, 293,
                              372, 77,  339, 105, 375, 208, 144, 338, 1058, 836};
  for (int seq = 0; seq <= 20; ++seq) {
    char name[16];
    std::snprintf(name, sizeof(name), "%04d.txt", seq);
    const auto poses = readKittiPoses(test::kittiDir() / "poses_orbslam3_estimated" / name);
    EXPECT_EQ(static_cast<int>(poses.size()), last_frame[seq] + 1) << name;
    EXPECT_TRUE(poses.front().isApprox(Eigen::Isometry3d::Identity(), 1e-6)) << name;
    for (const auto& T : poses) ASSERT_TRUE(isValidPose(T)) << name;
  }
}

TEST(KittiPoses, ReadsOdometryGroundTruth) {
  SLAMMOT_REQUIRE_KITTI();
  const auto poses = readKittiPoses(test::kittiDir() / "odometry/poses/00.txt");
  ASSERT_EQ(poses.size(), 4541u);
  EXPECT_NEAR(poses[1].translation().z(), 8.586941e-01, 1e-9);
}

TEST(KittiPoses, RoundTrip) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 10; ++i)
    poses.push_back(poseFromXyzRpy(i, -0.5 * i, 0.1, 0.01 * i, -0.02, 0.3 * i));
  test::TempDir dir("poses_rt");
  writeKittiPoses(dir.path() / "p.txt", poses);
  const auto back = readKittiPoses(dir.path() / "p.txt");
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) EXPECT_TRUE(back[i].isApprox(poses[i], 1e-8));
}

TEST(KittiPoses, CameraPosesToLidarPoses) {
  SLAMMOT_REQUIRE_KITTI();
  const KittiCalib calib = readKittiCalib(test::kittiDir() / "calib/0000.txt");
  const Eigen::Affine3d T_cam_velo = rectFromVelo(calib);
  // The camera drives 2 m along its optical axis (z) and turns left (about camera -y).
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  step.translation() = Eigen::Vector3d(0, 0, 2);
  step.linear() = Eigen::AngleAxisd(0.1, -Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto lidar = posesOfMountedSensor({Eigen::Isometry3d::Identity(), step}, T_cam_velo);
  ASSERT_EQ(lidar.size(), 2u);
  EXPECT_TRUE(lidar[0].isApprox(Eigen::Isometry3d::Identity(), 1e-9));
  EXPECT_NEAR(lidar[1].translation().x(), 2.0, 0.05);  // LiDAR forward
  EXPECT_NEAR(yawOf(lidar[1]), 0.1, 0.01);             // left turn = +yaw about LiDAR z
  // Exactly T_velo = Tr^-1 T_cam Tr (up to re-orthonormalisation of the 1e-7 calib).
  const Eigen::Matrix4d expected =
      (T_cam_velo.inverse(Eigen::Affine) * Eigen::Affine3d(step.matrix()) * T_cam_velo).matrix();
  EXPECT_TRUE(lidar[1].matrix().isApprox(expected, 1e-6));
  const auto traj = toTrajectory(lidar, 0.1);
  EXPECT_DOUBLE_EQ(traj[1].stamp_s, 0.1);
}

TEST(KittiPoses, CorruptFilesAreNamedErrors) {
  const std::string good = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  expectParseError([&] { parseKittiPoses(good + "1 0 0 0 0 1 0 0 0 0 1", "p"); }, "p", 2, 1,
                   "expected 12 columns, found 11");
  expectParseError([&] { parseKittiPoses(good + "1 0 0 0 0 1 0 0 0 0 1 0 5\n", "p"); }, "p", 2, 25,
                   "found 13");
  expectParseError([&] { parseKittiPoses(good + "1 0 0 0 0 1 0 zero 0 0 1 0\n", "p"); }, "p", 2, 15,
                   "'zero'");
  expectParseError([&] { parseKittiPoses("", "p"); }, "p", 1, 1, "empty pose file");
  expectParseError([&] { parseKittiPoses("2 0 0 0 0 1 0 0 0 0 1 0\n", "p"); }, "p", 1, 1,
                   "not orthonormal");
}

}  // namespace
}  // namespace slammot::eval
