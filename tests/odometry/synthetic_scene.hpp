#pragma once
// Test support: an analytic urban street (ground plane, building blocks, poles, parked cars as
// yawed boxes) and a spinning-LiDAR ray caster against it, with the sensor moving during the sweep.

#include <Eigen/Geometry>
#include <functional>
#include <random>
#include <vector>

#include "slammot/core/box3.hpp"
#include "slammot/core/point_cloud.hpp"

namespace slammot::test {

struct SyntheticScene {
  std::vector<Box3> boxes_world;  ///< Everything but the ground (z = 0).
};

/// A street along +x from x = -60 to length_m + 60: buildings both sides with gaps, poles, parked
/// cars, a few yawed boxes. Deterministic for a seed.
SyntheticScene makeStreetScene(unsigned seed, double length_m);

struct ScanPattern {
  int rings = 64;
  int azimuth_steps = 2048;
  double elevation_max_deg = 2.0;
  double elevation_min_deg = -24.8;
  double max_range_m = 120.0;
  double sweep_period_s = 0.1;
  double range_noise_sigma_m = 0.02;
};

/// A 32-ring, 720-column pattern: fast enough for unit tests, dense enough for the ICP.
inline ScanPattern smallPattern() {
  ScanPattern p;
  p.rings = 32;
  p.azimuth_steps = 720;
  return p;
}

/// One sweep starting at stamp_s. Column a fires at time offset a / azimuth_steps * period from
/// the pose T_world_sensor(stamp_s + offset); points are in the sensor frame at their firing time.
PointCloud castSweep(const SyntheticScene& scene,
                     const std::function<Eigen::Isometry3d(double)>& T_world_sensor, double stamp_s,
                     const ScanPattern& pattern, std::mt19937& rng,
                     const std::vector<Box3>& extra_boxes_world = {});

/// Range along the ray (origin, unit direction) to the first hit, or +inf.
double castRay(const SyntheticScene& scene, const std::vector<Box3>& extra_boxes_world,
               const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range_m);

}  // namespace slammot::test
