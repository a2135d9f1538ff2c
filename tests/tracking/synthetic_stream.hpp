#pragma once
// Synthetic detection streams for the tracking tests: targets with scripted world trajectories,
// seen from a given ego pose, with seeded box noise and scripted misses.

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/box3.hpp"
#include "slammot/core/detection.hpp"
#include "slammot/core/trajectory.hpp"

namespace slammot::test {

struct SyntheticTarget {
  std::function<Box3(double t_s)> box_world;  ///< True box at time t.
  std::function<bool(int frame)> visible = [](int) { return true; };
  double confidence = 0.85;
};

inline Box3 carBox(double x, double y, double yaw) {
  Box3 b;
  b.center_m = {x, y, 0.8};
  b.length_m = 4.5;
  b.width_m = 1.8;
  b.height_m = 1.6;
  b.yaw_rad = yaw;
  return b;
}

/// Detections of frame `frame` (time frame * dt) in the sensor frame of T_world_ego.
inline std::vector<Detection> detectTargets(const std::vector<SyntheticTarget>& targets, int frame,
                                            double dt_s, const Eigen::Isometry3d& T_world_ego,
                                            std::mt19937& rng, double sigma_pos_m = 0.05) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Detection> out;
  for (const SyntheticTarget& tg : targets) {
    if (!tg.visible(frame)) continue;
    Box3 w = tg.box_world(frame * dt_s);
    w.center_m += Eigen::Vector3d(n01(rng), n01(rng), 0.2 * n01(rng)) * sigma_pos_m;
    w.yaw_rad += 0.01 * n01(rng);
    Detection d;
    d.box_sensor = transformBox(T_world_ego.inverse(), w);
    d.confidence = tg.confidence;
    d.raw_score = tg.confidence;
    out.push_back(d);
  }
  return out;
}

/// Id of the output track nearest (BEV) to `truth` within `max_dist_m`, or -1.
inline int nearestTrackId(const std::vector<TrackOutput>& tracks, const Box3& truth,
                          double max_dist_m = 2.0) {
  int best = -1;
  double best_d = max_dist_m;
  for (const TrackOutput& t : tracks) {
    const double d = (t.box_world.center_m - truth.center_m).head<2>().norm();
    if (d < best_d) {
      best_d = d;
      best = t.id;
    }
  }
  return best;
}

}  // namespace slammot::test
