#pragma once
// Static geometry of a simulated world (docs/simulation.md, "Scene"): ground, buildings, obstacles.
// Built into the Embree scene once per run.

#include <vector>

#include <Eigen/Core>

#include "slammot/core/box3.hpp"

namespace slammot::sim {

/// Extruded footprint, world frame (ENU). Walls only: a roof is never seen by a sensor mounted
/// below it, and every building here is taller than the mount.
struct Building {
  std::vector<Eigen::Vector2d> footprint_m;  ///< Closed polygon (last != first), any orientation.
  double base_z_m = 0.0;
  double height_m = 10.0;
};

struct StaticWorld {
  /// Ground plane z = ground_z_m over [min, max] (xy); the road is part of it.
  Eigen::Vector2d ground_min_m{-500.0, -500.0};
  Eigen::Vector2d ground_max_m{500.0, 500.0};
  double ground_z_m = 0.0;
  std::vector<Building> buildings;
  std::vector<Box3> obstacles;  ///< Static boxes (bollards, walls, containers), world frame.
};

}  // namespace slammot::sim
