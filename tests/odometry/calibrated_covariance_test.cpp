// The odometry's calibrated covariance (OdometryConfig::calibrated_*, the model behind the reported
// ego covariance and NEES): the ICP's s^2 H^-1 grows with the scan's residual variance, the scale
// multiplies it exactly, the rotation term adds (k |rotation|)^2, the joint graph's weights do not
// move, and a predicted scan that a registration corrects does not stay in the chain.

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "slammot/core/se3.hpp"
#include "slammot/odometry/keyframe_tracker.hpp"
#include "slammot/odometry/lidar_odometry.hpp"
#include "slammot/odometry/scan_to_map_icp.hpp"
#include "slammot/odometry/voxel_downsample.hpp"
#include "synthetic_scene.hpp"

namespace slammot {
namespace {

struct TwoScans {
  test::SyntheticScene scene = test::makeStreetScene(3, 60.0);
  Eigen::Isometry3d T_a = poseFromXyzRpy(10.0, 0.3, 1.73, 0.0, 0.0, 0.02);
  Eigen::Isometry3d T_b = poseFromXyzRpy(11.2, 0.1, 1.75, 0.005, -0.005, 0.08);
  PointCloud a, b;
  TwoScans() {
    std::mt19937 rng(1);
    a = test::castSweep(
        scene, [&](double) { return T_a; }, 0.0, test::smallPattern(), rng);
    b = test::castSweep(
        scene, [&](double) { return T_b; }, 0.1, test::smallPattern(), rng);
  }
};

OdometryResult secondScan(const TwoScans& s, const OdometryConfig& config) {
  LidarOdometry odom(config, s.T_a);
  odom.registerScan(s.a, 0.0);
  return odom.registerScan(s.b, 0.1);
}

TEST(CalibratedCovariance, IcpCovarianceGrowsWithTheResidualVariance) {
  const TwoScans s;
  VoxelDownsampler ds;
  VoxelHashMap map(1.0, 20, 0.1);
  std::vector<Eigen::Vector3f> world;
  for (const auto& p : s.a.xyz_m) world.push_back((s.T_a * p.cast<double>()).cast<float>());
  map.addPoints(ds.downsample(world, 0.5), false);
  map.addPlaneSamples(world);
  const auto source = ds.downsample(s.b.xyz_m, 1.0);
  IcpOptions options;
  options.max_correspondence_m = 1.5;
  options.kernel_m = 3.0;  // weights near 1: s^2 is the plain residual variance
  double trace[2];
  for (int k = 0; k < 2; ++k) {
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.0f, k == 0 ? 0.05f : 0.15f);
    std::vector<Eigen::Vector3f> noisy = source;
    for (auto& p : noisy) p += Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
    const IcpResult r = alignScanToMap(noisy, map, s.T_b, options);
    ASSERT_TRUE(r.registered());
    trace[k] = r.covariance_ego.trace();
  }
  // Three times the point noise: more than twice, up to nine times the covariance (the point
  // terms' residual is the distance to the nearest map sample, whose 0.5 m spacing stays).
  EXPECT_GT(trace[1] / trace[0], 2.0);
  EXPECT_LT(trace[1] / trace[0], 9.0);
}

TEST(CalibratedCovariance, ScaleAndRotationTermLeaveTheWeightsAlone) {
  const TwoScans s;
  OdometryConfig c;
  c.calibrated_rotation_sigma_per_rad = 0.0;
  c.calibrated_covariance_scale = 0.4;
  const OdometryResult r1 = secondScan(s, c);
  c.calibrated_covariance_scale = 0.8;
  const OdometryResult r2 = secondScan(s, c);
  ASSERT_TRUE(r1.is_keyframe && r2.is_keyframe);
  EXPECT_GT(r1.calibrated_covariance_prevkf_kf.trace(), 0.0);
  EXPECT_TRUE(
      r2.calibrated_covariance_prevkf_kf.isApprox(2.0 * r1.calibrated_covariance_prevkf_kf, 1e-9));
  EXPECT_TRUE(r2.covariance_prevkf_kf == r1.covariance_prevkf_kf);  // the joint graph's weights
  // The scan's own s^2 H^-1 (the reported model's keyframe term) is the unscaled one: here the
  // only step of the chain.
  EXPECT_TRUE(
      (0.4 * r1.registration_covariance).isApprox(r1.calibrated_covariance_prevkf_kf, 1e-9));
  EXPECT_TRUE(r2.registration_covariance == r1.registration_covariance);
  c.calibrated_rotation_sigma_per_rad = 0.01;
  const OdometryResult r3 = secondScan(s, c);
  const double angle = rotationAngle(r3.T_prevkf_kf);
  const Matrix6d added = r3.calibrated_covariance_prevkf_kf - r2.calibrated_covariance_prevkf_kf;
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(added(i, i), i < 3 ? 0.0 : std::pow(0.01 * angle, 2), 1e-12) << i;
}

TEST(CalibratedCovariance, APredictedScanDoesNotStayInTheCalibratedChain) {
  KeyframeTracker kf({1.0, 10.0, 0.0});
  const Matrix6d small = Matrix6d::Identity() * 1e-6;
  const Matrix6d loose = Matrix6d::Identity() * 0.25;
  OdometryResult r;
  kf.addFrame(Eigen::Isometry3d::Identity(), small, small, 0.0, true, &r);
  kf.addFrame(poseFromXyzRpy(0.6, 0, 0, 0, 0, 0), loose, loose, 0.1, false, &r);  // predicted
  kf.addFrame(poseFromXyzRpy(1.2, 0, 0, 0, 0, 0), small, small, 0.2, true, &r);
  ASSERT_TRUE(r.is_keyframe);
  EXPECT_GT(r.covariance_prevkf_kf(0, 0), 0.25);                      // the weights keep it
  EXPECT_NEAR(r.calibrated_covariance_prevkf_kf(0, 0), 1e-6, 1e-12);  // the model does not
}

TEST(CalibratedCovariance, RejectsUnusableKeysNamingThem) {
  for (int k = 0; k < 2; ++k) {
    OdometryConfig c;
    (k == 0 ? c.calibrated_covariance_scale : c.calibrated_rotation_sigma_per_rad) = -1.0;
    const std::string key =
        k == 0 ? "calibrated_covariance_scale" : "calibrated_rotation_sigma_per_rad";
    try {
      validateOdometryConfig(c);
      FAIL() << key;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace slammot
