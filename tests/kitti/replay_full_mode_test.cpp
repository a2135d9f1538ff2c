// Mode (a) end to end on real scans: KITTI odometry sequence 00, frames 0-5, laid out as a
// tracking root (symlinked scans, the published velodyne-to-camera Tr), no detections.

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "driver/replay/kitti_replay.hpp"
#include "driver/replay/kitti_replay_report.hpp"
#include "eval/kitti/poses.hpp"
#include "replay_test_util.hpp"
#include "slammot/core/se3.hpp"
#include "test_paths.hpp"

namespace slammot::driver {
namespace {

/// The 12 numbers after "Tr:" in calib_Tr_only.txt.
Eigen::Matrix<double, 3, 4> readOdometryTr(const std::filesystem::path& file) {
  std::istringstream in(test::readText(file));
  std::string key;
  in >> key;
  EXPECT_EQ(key, "Tr:");
  Eigen::Matrix<double, 3, 4> Tr;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) in >> Tr(r, c);
  EXPECT_FALSE(in.fail());
  return Tr;
}

TEST(KittiReplayFullMode, OdometrySequence00RunsEndToEndAndFollowsGroundTruth) {
  SLAMMOT_REQUIRE_KITTI();
  const auto odom = test::kittiDir() / "odometry";
  test::TempDir dir("full_mode");
  const auto root = dir.path() / "kitti";
  eval::KittiCalib calib = test::syntheticCalib();
  calib.Tr_velo_cam = readOdometryTr(odom / "sequences/00/calib_Tr_only.txt");  // already rectified
  eval::writeKittiCalib(root / "calib/0000.txt", calib);
  std::filesystem::create_directories(root / "velodyne");
  std::filesystem::create_directory_symlink(odom / "sequences/00/velodyne", root / "velodyne/0000");
  eval::writeAb3dmotDetections(dir.path() / "dets", "0000", eval::DetectionsPerFrame(6), calib);
  test::writeText(dir.path() / "seqmap", "0000 empty 000000 000005\n");

  KittiReplayConfig config;
  config.inputs = {root, dir.path() / "dets", dir.path() / "seqmap", std::nullopt,
                   PoseFileFrame::kCamera};
  config.methods = resolveMethods({PipelineMethod::kSeparate, PipelineMethod::kConf}, {}, "test");
  config.out = dir.path() / "out";
  config.progress = false;
  std::ostringstream log;
  const KittiReplayResult result = runKittiReplay(config, log);
  ASSERT_TRUE(result.full_mode) << log.str();
  EXPECT_NE(log.str().find("full SLAMMOT"), std::string::npos);
  EXPECT_FALSE(canEvaluateKittiReplay(config, result));  // no labels: files only

  // Ground truth: camera-0 poses -> LiDAR poses with the same Tr.
  std::vector<Eigen::Isometry3d> gt_cam = eval::readKittiPoses(odom / "poses/00.txt");
  gt_cam.resize(6);
  const auto gt = eval::posesOfMountedSensor(gt_cam, eval::rectFromVelo(calib));
  for (const MethodReplayResult& m : result.methods) {
    EXPECT_EQ(m.frames, 6);
    EXPECT_GT(m.total.odometry_ms, 0.0) << m.method;
    ASSERT_EQ(m.T_world_ego.size(), 1u);
    const auto& est = m.T_world_ego[0];
    ASSERT_EQ(est.size(), 6u);
    const Eigen::Isometry3d rel_est = est[0].inverse() * est[5];
    const Eigen::Isometry3d rel_gt = gt[0].inverse() * gt[5];
    const Eigen::Vector3d t_est = rel_est.translation(), t_gt = rel_gt.translation();
    EXPECT_GT(t_gt.norm(), 4.0);  // the car drove 4.3 m
    // Direction and heading follow the ground truth; the distance is short by ~17% (3.56 m vs
    // 4.29 m, from LidarOdometry itself, not the replay), hence the wide band on the length.
    EXPECT_GT(t_est.normalized().dot(t_gt.normalized()), std::cos(0.08)) << m.method;
    EXPECT_GT(t_est.norm() / t_gt.norm(), 0.75) << m.method;
    EXPECT_LT(t_est.norm() / t_gt.norm(), 1.10) << m.method;
    EXPECT_LT(rotationAngle(rel_est.inverse() * rel_gt), 0.02) << m.method;
    EXPECT_TRUE(std::filesystem::exists(m.data_dir / "0000.txt"));
  }
}

}  // namespace
}  // namespace slammot::driver
