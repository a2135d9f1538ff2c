#pragma once
// Visible fraction per object (docs/simulation.md): rays that hit the object in the scan / rays
// that would hit it with every other object removed. Only rays that can reach the object's swept
// box count; for each, the unoccluded answer is an exact ray-box test against the object (the
// same interpolated transform Embree uses) compared with the static geometry behind: the scan's
// own hit when that was static, else a re-cast against the static scene alone.

#include <vector>

#include "sim/lidar/lidar_scanner.hpp"
#include "sim/lidar/scene.hpp"

namespace slammot::sim {

struct ObjectVisibility {
  int rays_hit = 0;         ///< Rays whose first hit is the object (before noise and drop-out).
  int rays_unoccluded = 0;  ///< Rays that would hit it with every other object removed.
  double visible_fraction = 0.0;  ///< rays_hit / rays_unoccluded, 0 when it would get none.
};

/// One entry per scene.objects(), same order. `scan` must come from `scanner` on `scene`.
std::vector<ObjectVisibility> computeVisibility(const Scene& scene, const LidarScanner& scanner,
                                                const ScanResult& scan);

}  // namespace slammot::sim
