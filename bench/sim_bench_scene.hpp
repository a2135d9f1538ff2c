#pragma once
// The scene every ray-cast benchmark of bench_sim uses: the default scenario's static world, 30
// moving cars around the junction, the sensor where the ego waits.

#include <vector>

#include <Eigen/Geometry>

#include "sim/lidar/scene.hpp"
#include "sim/simulation.hpp"

namespace slammot::sim::bench {

inline const Scenario& defaultScenario() {
  static const Scenario s = loadScenario("intersection-occlusion");
  return s;
}

/// 30 cars around the junction, the sensor where the ego waits.
inline std::vector<SceneObject> junctionTraffic() {
  std::vector<SceneObject> objects;
  for (int i = 0; i < 30; ++i) {
    slammot::Box3 b;
    const bool ew = i % 2 == 0;
    const double along = -90.0 + 6.0 * i;
    b.center_m = ew ? Eigen::Vector3d(along, (i % 4 == 0) ? 1.6 : -4.8, 0.75)
                    : Eigen::Vector3d((i % 4 == 1) ? 1.6 : -1.6, along, 0.75);
    b.length_m = 4.5;
    b.width_m = 1.8;
    b.height_m = 1.5;
    b.yaw_rad = ew ? 0.0 : 1.5707963;
    SceneObject o{i, b, b};
    o.box_end_world.center_m += (ew ? Eigen::Vector3d(1.2, 0, 0) : Eigen::Vector3d(0, 1.2, 0));
    objects.push_back(o);
  }
  return objects;
}

inline Eigen::Isometry3d sensorPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(4.8, -20.7, 1.73);
  T.linear() = Eigen::AngleAxisd(1.5707963, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

/// One sweep later: the sensor has moved 1 m along world y (10 m/s).
inline Eigen::Isometry3d sensorEndPose() {
  Eigen::Isometry3d T = sensorPose();
  T.translation().y() += 1.0;
  return T;
}

}  // namespace slammot::sim::bench
