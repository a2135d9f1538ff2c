#pragma once
// A moving ego passing a wall and a parked car, for the persistent false-positive tests: the
// clutter is fixed in the world, so its sensor-frame returns move frame to frame.

#include <cstdint>
#include <cstring>
#include <vector>

#include "synthetic.hpp"

namespace slammot::test {

struct GhostScene {
  Frame frame;
  GroundTruthFrame gt;
};

/// Ego `ego_step_m` further along its x axis each frame; wall returns at sensor x = 25 m in frame 0
/// (y in [-20, 20] m), unless `wall_visible` is false; a parked car (id 500) with 300 returns;
/// ground returns; `moving` cars in front of the ego.
inline GhostScene ghostScene(int index, bool wall_visible = true, int moving = 6,
                             double ego_step_m = 0.3) {
  GhostScene s;
  s.frame = emptyFrame(index);
  s.gt = gtFrame(index, {});
  const Eigen::Isometry3d T0 = testEgoPose();
  s.gt.T_world_ego = T0 * Eigen::Translation3d(ego_step_m * index, 0.0, 0.0);
  const Eigen::Isometry3d T_ego_0 = s.gt.T_world_ego.inverse() * T0;
  GroundTruthObject parked = carAt(500, 12.0, -1.2, 300, 1.0, T0, -1.2);
  parked.parked = true;
  s.gt.objects.push_back(parked);
  const Box3 pb = sensorBox(s.gt, parked);
  auto add = [&](const Eigen::Vector3d& p, std::int32_t id) {
    s.frame.points.xyz_m.push_back(p.cast<float>());
    s.gt.point_hit_id.push_back(id);
  };
  for (int i = 0; i < 400; ++i) {
    if (wall_visible)
      add(T_ego_0 * Eigen::Vector3d(25.0, -20.0 + 0.1 * i, -1.0 + 0.004 * i), kHitBuilding);
    add(Eigen::Vector3d(5.0 + 0.05 * i, -8.0 + 0.04 * i, -1.73), kHitGround);
    add(pb.center_m + Eigen::Vector3d(0.0, 0.0, 0.3), 500);
  }
  for (int i = 0; i < moving; ++i) {
    s.gt.objects.push_back(carAt(i, 8.0 + 4.0 * i + 0.1 * index, 0.4 * i, 20 + 40 * i,
                                 0.5 + 0.08 * i, s.gt.T_world_ego));
  }
  return s;
}

/// FNV-1a over the bits of every emitted field, the source ids included.
inline std::uint64_t hashDetections(const std::vector<Detection>& dets, const std::vector<int>& src,
                                    std::uint64_t h = 1469598103934665603ULL) {
  auto mix = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  };
  for (std::size_t i = 0; i < dets.size(); ++i) {
    const Box3& x = dets[i].box_sensor;
    const double v[] = {x.center_m.x(), x.center_m.y(),     x.center_m.z(),
                        x.length_m,     x.width_m,          x.height_m,
                        x.yaw_rad,      dets[i].confidence, dets[i].raw_score};
    mix(v, sizeof(v));
    const int cls = static_cast<int>(dets[i].cls);
    mix(&cls, sizeof(cls));
    mix(&src[i], sizeof(int));
  }
  return h;
}

}  // namespace slammot::test
