#pragma once
// Distances from a point to a network's lanes, for placing scene geometry beside the roads.

#include <Eigen/Core>
#include <algorithm>

#include "sumo_xml.hpp"

namespace slammot::sim {

inline double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Distance from p to the nearest lane edge (negative inside a lane).
inline double laneClearance(const Eigen::Vector2d& p, const NetInfo& net) {
  double best = 1e300;
  for (const LaneShape& lane : net.lanes)
    for (std::size_t i = 0; i + 1 < lane.points_m.size(); ++i)
      best = std::min(
          best, segmentDistance(p, lane.points_m[i], lane.points_m[i + 1]) - 0.5 * lane.width_m);
  return best;
}

}  // namespace slammot::sim
