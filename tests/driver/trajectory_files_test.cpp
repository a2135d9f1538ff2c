// TUM trajectory text and the run's trajectories/ files (synthetic stream, no SUMO).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "driver/run/trajectory_outputs.hpp"
#include "driver_test_stream.hpp"
#include "eval/trajectory/tum_file.hpp"

namespace slammot::driver {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(TumFile, OneLineTimestampPositionQuaternionXyzw) {
  const Trajectory t{{0.1, pose(1, 2, 3, M_PI / 2)}, {0.2, pose(-4.5, 0, 0.25, 1.5 * M_PI)}};
  EXPECT_EQ(eval::formatTumTrajectory(t),
            "0.100000 1.000000000 2.000000000 3.000000000 0.000000000 0.000000000 0.707106781 "
            "0.707106781\n"
            "0.200000 -4.500000000 0.000000000 0.250000000 0.000000000 0.000000000 -0.707106781 "
            "0.707106781\n")
      << "270 deg about z is written with qw >= 0";
}

TEST(TumFile, InvalidPoseIsAnError) {
  Trajectory t{{0.0, pose(0, 0, 0, 0)}, {0.1, pose(std::nan(""), 0, 0, 0)}};
  EXPECT_THROW(eval::formatTumTrajectory(t), std::invalid_argument);
  t[1] = {std::numeric_limits<double>::infinity(), pose(0, 0, 0, 0)};
  EXPECT_THROW(eval::formatTumTrajectory(t), std::invalid_argument);
}

/// The first pose of every line-based file, as its numbers.
std::vector<double> firstLine(const std::string& text) {
  std::istringstream in(text.substr(0, text.find('\n')));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

TEST(RunTrajectoryFiles, EstimateMovedByTheKnownStartIntoTheWorldFrame) {
  auto run = test::runSynthetic({"conf"});
  // An estimate in its own frame (as odometry gives: starts at identity), drifting 1 m by the end.
  auto& est = run.record.methods[0].estimate;
  const Eigen::Isometry3d T_first_inv = est.front().T_world_ego.inverse();
  for (std::size_t f = 0; f < est.size(); ++f) {
    est[f].T_world_ego = T_first_inv * est[f].T_world_ego;
    est[f].T_world_ego.translation().y() +=
        static_cast<double>(f) / static_cast<double>(est.size() - 1);
  }
  const auto files = runTrajectoryFiles(run.record);
  std::map<std::string, std::string> byName(files.begin(), files.end());
  for (const char* name :
       {"trajectories/gt_ego.tum", "trajectories/conf_ego.tum", "trajectories/gt_ego_lidar.txt",
        "trajectories/conf_ego_lidar.txt", "trajectories/FRAMES.txt"})
    ASSERT_TRUE(byName.count(name)) << name;
  const std::string& gt = byName["trajectories/gt_ego.tum"];
  const std::string& conf = byName["trajectories/conf_ego.tum"];
  EXPECT_EQ(std::count(conf.begin(), conf.end(), '\n'), static_cast<long>(run.record.frameCount()));
  EXPECT_EQ(firstLine(conf), firstLine(gt)) << "known start: the first poses coincide";
  EXPECT_NE(conf.substr(conf.rfind('\n', conf.size() - 2)),
            gt.substr(gt.rfind('\n', gt.size() - 2)));
  const std::vector<double> k = firstLine(byName["trajectories/conf_ego_lidar.txt"]);
  const std::vector<double> tum = firstLine(conf);
  ASSERT_EQ(k.size(), 12u);
  EXPECT_NEAR(k[3], tum[1], 1e-6);
  EXPECT_NEAR(k[7], tum[2], 1e-6);
  EXPECT_NEAR(k[11], tum[3], 1e-6);

  run.record.methods[0].estimate.pop_back();  // no pose per frame: no file, like no ATE
  EXPECT_EQ(runTrajectoryFiles(run.record).size(), 3u);
}

}  // namespace
}  // namespace slammot::driver
