// A real short run (SUMO, LiDAR odometry) through the `slammot` binary: its TUM files read back
// by code of this test alone, in the TUM RGB-D format evo reads, give the ATE RMSE results.json
// states (the project's convention: the known start, first estimated pose put on the first
// ground-truth pose, nothing else fitted).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "driver_test_stream.hpp"

namespace {

struct TumPose {
  double t = 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
};

/// Strict TUM: 8 space-separated numbers a line, unit quaternion, increasing stamps, no header.
std::vector<TumPose> readTum(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<TumPose> poses;
  for (std::string line; std::getline(in, line);) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ' '), 7) << path << ": " << line;
    std::istringstream s(line);
    double v[8];
    for (double& x : v) s >> x;
    EXPECT_FALSE(s.fail()) << path << ": " << line;
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen's order is w, x, y, z
    EXPECT_NEAR(q.norm(), 1.0, 1e-6) << line;
    TumPose p{v[0], Eigen::Isometry3d::Identity()};
    p.T.linear() = q.normalized().toRotationMatrix();
    p.T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    if (!poses.empty()) {
      EXPECT_GT(p.t, poses.back().t) << path;
    }
    poses.push_back(p);
  }
  return poses;
}

/// ATE RMSE from the known start, the estimate paired with the ground truth by stamp.
double ateRmse(const std::vector<TumPose>& gt, const std::vector<TumPose>& est) {
  EXPECT_EQ(gt.size(), est.size());
  const Eigen::Isometry3d T_start = gt.front().T * est.front().T.inverse();
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < gt.size() && i < est.size(); ++i) {
    EXPECT_NEAR(gt[i].t, est[i].t, 1e-6);
    sum_sq += (gt[i].T.translation() - (T_start * est[i].T).translation()).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(gt.size()));
}

TEST(TrajectoryFiles, TumFilesReproduceTheRunsAte) {
  const auto dir = slammot::test::freshTempDir("slammot_tum_ate");
  const std::string cmd =
      std::string(SLAMMOT_CLI_PATH) +
      " run smoke --method conf,separate --frames 40 --quiet --no-report --out " + dir.string() +
      " > " + (dir.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream results_file(dir / "results.json");
  const auto results = nlohmann::json::parse(results_file);
  const auto gt = readTum(dir / "trajectories" / "gt_ego.tum");
  ASSERT_EQ(gt.size(), 40u);
  for (const auto& m : results.at("methods")) {
    const std::string method = m.at("method").get<std::string>();
    const double stated = m.at("ate_rmse").get<double>();
    const double ours = ateRmse(gt, readTum(dir / "trajectories" / (method + "_ego.tum")));
    EXPECT_NEAR(ours, stated, 1e-3) << method;
    // LiDAR odometry is never exact: a zero would mean the estimate file is the ground truth.
    EXPECT_GT(ours, 1e-4) << method;
    std::printf("%s: ATE RMSE from TUM %.6f m, results.json %.6f m\n", method.c_str(), ours,
                stated);
  }
}

}  // namespace
