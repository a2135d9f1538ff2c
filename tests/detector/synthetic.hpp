#pragma once
// Synthetic ground truth for the detector emulator tests: cars at chosen sensor-frame ranges with
// chosen points on object and visible fraction, seen from a non-trivial ego pose.

#include <cmath>
#include <vector>

#include "sim/detector/detector_emulator.hpp"
#include "slammot/core/se3.hpp"

namespace slammot::test {

inline Eigen::Isometry3d testEgoPose() { return poseFromXyzRpy(120.0, -45.0, 3.0, 0.0, 0.0, 0.7); }

/// A KITTI-mean car whose centre lies at (range, azimuth) in the sensor frame, on flat ground 1.73
/// m below the sensor.
inline GroundTruthObject carAt(int id, double range_m, double azimuth_rad, int points,
                               double visible_fraction, const Eigen::Isometry3d& T_world_ego,
                               double yaw_sensor_rad = 0.3) {
  Box3 b;
  b.center_m = Eigen::Vector3d(range_m * std::cos(azimuth_rad), range_m * std::sin(azimuth_rad),
                               -1.73 + 0.765);
  b.length_m = 3.88;
  b.width_m = 1.63;
  b.height_m = 1.53;
  b.yaw_rad = yaw_sensor_rad;
  GroundTruthObject o;
  o.id = id;
  o.cls = ObjectClass::kCar;
  o.box_world = transformBox(T_world_ego, b);
  o.points_on_object = points;
  o.visible_fraction = visible_fraction;
  return o;
}

inline GroundTruthFrame gtFrame(int index, std::vector<GroundTruthObject> objects) {
  GroundTruthFrame gt;
  gt.index = index;
  gt.stamp_s = 0.1 * index;
  gt.T_world_ego = testEgoPose();
  gt.objects = std::move(objects);
  return gt;
}

inline Frame emptyFrame(int index) {
  Frame f;
  f.index = index;
  f.stamp_s = 0.1 * index;
  return f;
}

/// Sensor-frame GT box of an object (what detections are compared against).
inline Box3 sensorBox(const GroundTruthFrame& gt, const GroundTruthObject& o) {
  return transformBox(gt.T_world_ego.inverse(), o.box_world);
}

inline sim::DetectorConfig configFor(const std::string& profile, std::uint64_t seed) {
  sim::DetectorConfig c;
  c.profile = sim::detectorProfileByName(profile);
  c.seed = seed;
  return c;
}

/// A wall of building returns at x = 25 m, ground returns, and a parked car with its returns.
struct ClutterScene {
  Frame frame;
  GroundTruthFrame gt;
};
inline ClutterScene clutterScene(int index) {
  ClutterScene s;
  s.frame = emptyFrame(index);
  s.gt = gtFrame(index, {});
  GroundTruthObject parked = carAt(500, 12.0, -1.2, 300, 1.0, s.gt.T_world_ego, -1.2);
  parked.parked = true;
  s.gt.objects.push_back(parked);
  const Box3 pb = sensorBox(s.gt, parked);
  for (int i = 0; i < 400; ++i) {
    const float y = -20.0f + 0.1f * i;
    s.frame.points.xyz_m.emplace_back(25.0f, y, -1.0f + 0.004f * i);
    s.gt.point_hit_id.push_back(kHitBuilding);
    s.frame.points.xyz_m.emplace_back(5.0f + 0.05f * i, -8.0f + 0.04f * i, -1.73f);
    s.gt.point_hit_id.push_back(kHitGround);
    s.frame.points.xyz_m.emplace_back((pb.center_m + Eigen::Vector3d(0.0, 0.0, 0.3)).cast<float>());
    s.gt.point_hit_id.push_back(500);
  }
  return s;
}

}  // namespace slammot::test
