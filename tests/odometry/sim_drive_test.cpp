// LiDAR odometry on raw simulated HDL-64E sweeps (points at their firing time, as a real sensor
// reports them): drift stays under 0.5 % of the distance travelled (issue 5) on the smoke and the
// default scenario, with dynamic-point removal (ground-truth boxes) and without it; and through
// the whole pipeline, where the boxes come from the emulated detections and the tracks.

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <tuple>

#include "driver/run/resolved_run.hpp"
#include "driver/run/sim_frame_source.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/simulation.hpp"
#include "slammot/core/se3.hpp"
#include "slammot/odometry/lidar_odometry.hpp"
#include "slammot/pipeline/slam_mot.hpp"

namespace slammot {
namespace {

struct DriveFigures {
  double distance_m = 0.0;
  double final_error_m = 0.0;
  double sum_sq_m2 = 0.0;
  int frames = 0;
  Eigen::Vector3d prev_gt_m = Eigen::Vector3d::Zero();

  // The estimate starts wherever the method puts it; the known start aligns it to the GT.
  void add(const Eigen::Isometry3d& T_gt, const Eigen::Isometry3d& T_est_aligned) {
    const double err = (T_est_aligned.translation() - T_gt.translation()).norm();
    if (frames > 0) distance_m += (T_gt.translation() - prev_gt_m).norm();
    prev_gt_m = T_gt.translation();
    sum_sq_m2 += err * err;
    final_error_m = err;
    ++frames;
  }
  double rmse_m() const { return std::sqrt(sum_sq_m2 / std::max(1, frames)); }
  std::string summary() const {
    return std::to_string(frames) + " frames, " + std::to_string(distance_m) + " m, final error " +
           std::to_string(final_error_m) + " m (" +
           std::to_string(100.0 * final_error_m / distance_m) + " %), ATE RMSE " +
           std::to_string(rmse_m()) + " m";
  }
};

std::vector<Box3> movingBoxesSensor(const GroundTruthFrame& gt) {
  std::vector<Box3> out;
  const Eigen::Isometry3d T_ego_world = gt.T_world_ego.inverse();
  for (const GroundTruthObject& o : gt.objects)
    if (!o.parked) out.push_back(transformBox(T_ego_world, o.box_world));
  return out;
}

using DriveParam = std::tuple<std::string, int, bool>;  // scenario, frames, remove_dynamic
class SimDrive : public ::testing::TestWithParam<DriveParam> {};

TEST_P(SimDrive, DriftUnderHalfPercentOnRawSweeps) {
  const auto& [name, frames, remove_dynamic] = GetParam();
  sim::SimulatedRun run(sim::loadScenario(name));
  OdometryConfig config;
  config.remove_dynamic = remove_dynamic;
  LidarOdometry odom(config);  // starts at identity, as the pipeline does
  DriveFigures f;
  Eigen::Isometry3d T_align = Eigen::Isometry3d::Identity();
  sim::SimFrame sf;
  for (int n = 0; n < frames && run.next(sf); ++n) {
    const OdometryResult r =
        odom.registerScan(sf.frame.points, sf.frame.stamp_s, movingBoxesSensor(sf.gt));
    ASSERT_TRUE(isValidPose(r.T_world_ego)) << "frame " << n;
    if (n == 0) T_align = sf.gt.T_world_ego * r.T_world_ego.inverse();
    f.add(sf.gt.T_world_ego, T_align * r.T_world_ego);
  }
  std::cout << name << " remove_dynamic=" << remove_dynamic << ": " << f.summary() << "\n";
  ASSERT_GT(f.distance_m, 50.0);
  EXPECT_LT(f.final_error_m, 0.005 * f.distance_m) << f.summary();
}

INSTANTIATE_TEST_SUITE_P(Odometry, SimDrive,
                         ::testing::Values(DriveParam{"smoke", 100, true},
                                           DriveParam{"smoke", 100, false},
                                           DriveParam{"intersection-occlusion", 360, true},
                                           DriveParam{"intersection-occlusion", 150, false}));

TEST(SimDrivePipeline, SeparateDriftUnderHalfPercent) {
  driver::RunOptions smoke;
  smoke.scenario = "smoke";
  const driver::ResolvedRun run = driver::resolveRun(smoke);
  auto source = driver::makeSimFrameSource(run.scenario, run.detector);
  SlamMot pipeline(slamMotConfigFor(PipelineMethod::kSeparate));
  driver::StreamFrame sf;
  Eigen::Isometry3d T_align = Eigen::Isometry3d::Identity();
  DriveFigures f;
  for (int n = 0; n < 100 && source->next(sf); ++n) {
    const SlamMotFrameResult r = pipeline.process(sf.frame);
    if (n == 0) T_align = sf.gt.T_world_ego * r.T_world_ego.inverse();
    f.add(sf.gt.T_world_ego, T_align * r.T_world_ego);
  }
  std::cout << "smoke pipeline (separate): " << f.summary() << "\n";
  ASSERT_GT(f.distance_m, 50.0);
  EXPECT_LT(f.final_error_m, 0.005 * f.distance_m) << f.summary();
}

}  // namespace
}  // namespace slammot
