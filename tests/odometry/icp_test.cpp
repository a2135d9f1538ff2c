// Point-to-point ICP recovers a known rigid transform of a structured street cloud (ground, walls,
// poles, cars) from perturbed starts, in both directions.

#include <gtest/gtest.h>

#include <random>

#include "slammot/core/se3.hpp"
#include "slammot/odometry/scan_to_map_icp.hpp"
#include "slammot/odometry/voxel_downsample.hpp"
#include "synthetic_scene.hpp"

namespace slammot {
namespace {

using test::ScanPattern;
using test::smallPattern;

PointCloud staticScan(const test::SyntheticScene& scene, const Eigen::Isometry3d& T_world_sensor,
                      unsigned seed) {
  std::mt19937 rng(seed);
  return test::castSweep(
      scene, [&](double) { return T_world_sensor; }, 0.0, smallPattern(), rng);
}

struct Fixture {
  test::SyntheticScene scene = test::makeStreetScene(3, 60.0);
  Eigen::Isometry3d T_world_a = poseFromXyzRpy(10.0, 0.3, 1.73, 0.0, 0.0, 0.02);
  Eigen::Isometry3d T_world_b = poseFromXyzRpy(11.4, 0.1, 1.75, 0.01, -0.005, 0.09);
};

VoxelHashMap mapFrom(const PointCloud& scan, const Eigen::Isometry3d& T_world_sensor) {
  VoxelDownsampler ds;
  VoxelHashMap map(1.0, 20, 0.1);
  std::vector<Eigen::Vector3f> world;
  for (const auto& p : scan.xyz_m)
    world.push_back((T_world_sensor * p.cast<double>()).cast<float>());
  // As the odometry fills it: downsampled samples, planes from every point.
  map.addPoints(ds.downsample(world, 0.5), false);
  map.addPlaneSamples(world);
  return map;
}

void expectRecovers(const VoxelHashMap& map, const PointCloud& source_scan,
                    const Eigen::Isometry3d& T_true, unsigned seed) {
  VoxelDownsampler ds;
  const auto source = ds.downsample(ds.downsample(source_scan.xyz_m, 0.5), 1.5);
  ASSERT_GT(source.size(), 300u);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  IcpOptions options;
  options.max_correspondence_m = 3.0;
  options.kernel_m = 1.0;
  for (int trial = 0; trial < 6; ++trial) {
    Vector6d xi;
    xi << 0.5 * u(rng), 0.5 * u(rng), 0.1 * u(rng), 0.01 * u(rng), 0.01 * u(rng), 0.05 * u(rng);
    const Eigen::Isometry3d T_init = T_true * expSE3(xi);
    const IcpResult r = alignScanToMap(source, map, T_init, options);
    ASSERT_TRUE(r.registered()) << trial;
    const Eigen::Isometry3d err = T_true.inverse() * r.T_world_ego;
    EXPECT_LT(err.translation().norm(), 0.03) << "trial " << trial;
    EXPECT_LT(rotationAngle(err), 0.1 * M_PI / 180.0) << "trial " << trial;
    EXPECT_GT(r.inliers, 100);
    EXPECT_TRUE(r.covariance_ego.allFinite());
    EXPECT_GT(r.covariance_ego.diagonal().minCoeff(), 0.0);
  }
}

TEST(ScanToMapIcp, RecoversKnownTransformForward) {
  Fixture f;
  const PointCloud scan_a = staticScan(f.scene, f.T_world_a, 1);
  const PointCloud scan_b = staticScan(f.scene, f.T_world_b, 2);
  expectRecovers(mapFrom(scan_a, f.T_world_a), scan_b, f.T_world_b, 10);
}

TEST(ScanToMapIcp, RecoversKnownTransformInverse) {
  Fixture f;
  const PointCloud scan_a = staticScan(f.scene, f.T_world_a, 1);
  const PointCloud scan_b = staticScan(f.scene, f.T_world_b, 2);
  expectRecovers(mapFrom(scan_b, f.T_world_b), scan_a, f.T_world_a, 20);
}

TEST(ScanToMapIcp, RejectsWithoutOverlap) {
  Fixture f;
  const PointCloud scan_a = staticScan(f.scene, f.T_world_a, 1);
  const VoxelHashMap map = mapFrom(scan_a, f.T_world_a);
  VoxelDownsampler ds;
  const auto source = ds.downsample(scan_a.xyz_m, 1.5);
  const Eigen::Isometry3d far = poseFromXyzRpy(5000.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  const IcpResult r = alignScanToMap(source, map, far, IcpOptions{});
  EXPECT_EQ(r.status, IcpStatus::kTooFewCorrespondences);
  EXPECT_TRUE(r.T_world_ego.isApprox(far));
  const IcpResult empty = alignScanToMap({}, map, far, IcpOptions{});
  EXPECT_FALSE(empty.registered());
}

TEST(Adjoint, MapsRightToLeftPerturbation) {
  const Eigen::Isometry3d T = poseFromXyzRpy(1.0, -2.0, 0.5, 0.1, 0.2, -0.3);
  Vector6d xi;
  xi << 0.01, -0.02, 0.005, 0.002, -0.001, 0.003;
  const Eigen::Isometry3d right = T * expSE3(xi);
  const Eigen::Isometry3d left = expSE3(adjointSE3(T) * xi) * T;
  EXPECT_TRUE(right.isApprox(left, 1e-9));
}

}  // namespace
}  // namespace slammot
